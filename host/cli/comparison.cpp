// comparison.cpp — see comparison.hpp.
#include "cli/comparison.hpp"

#include <chrono>
#include <cmath>
#include <type_traits>

#include "attsim/dynamics/jacobi_integral.hpp"
#include "attsim/sim/simulator.hpp"
#include "cli/attitude_error.hpp"
#include "cli/firmware_run.hpp"
#include "cli/interrupt.hpp"
#include "scenario/params_cast.hpp"

namespace attsim::cli {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// max |E_k − E_0| / |E_0| of a series (|E_0| floored at the smallest normal, so E_0 = 0 stays finite).
double relative_drift(const std::vector<double>& e) {
  if (e.empty()) return 0.0;
  const double scale = std::fmax(std::fabs(e.front()), 2.2250738585072014e-308);
  double worst = 0.0;
  for (double x : e) worst = std::fmax(worst, std::fabs(x - e.front()) / scale);
  return worst;
}

}  // namespace

std::vector<reference::Real> report_times(const host::Scenario& s) {
  const std::uint64_t n = host::total_steps(s) / host::steps_per_output(s);
  std::vector<reference::Real> t(n + 1);
  for (std::uint64_t k = 0; k <= n; ++k)
    t[k] = reference::Real(s.params.t0) + static_cast<reference::Real>(k) * reference::Real(s.run.output_every);
  return t;
}

reference::ReferenceRun checked_reference(const host::Scenario& s, const reference::ReferenceOptions& options,
                                          ReferenceCheck& check) {
  const std::vector<reference::Real> times = report_times(s);
  const IgrfFieldParams<double>* igrf = s.field.is_igrf() ? &s.field.igrf : nullptr;  // the same field as the firmware
  reference::ReferenceRun run = reference::propagate_reference(s.params, s.passive.rods, s.passive.eddy, igrf, times, options);
  reference::ReferenceOptions tight = options;
  tight.tolerance = options.tolerance / 100;
  const reference::ReferenceRun fine = reference::propagate_reference(s.params, s.passive.rods, s.passive.eddy, igrf, times, tight);
  check = ReferenceCheck{};
  check.tolerance = static_cast<double>(options.tolerance);
  check.wall_time_s = run.wall_time_s;
  check.tight_wall_time_s = fine.wall_time_s;
  check.steps = run.steps;
  check.tight_steps = fine.steps;
  check.max_orthonormality_error =
      static_cast<double>(std::fmax(run.max_orthonormality_error, fine.max_orthonormality_error));
  check.self_check_angle_series.resize(times.size());
  std::vector<double> energy(times.size());
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double angle = static_cast<double>(attitude_error_angle(run.samples[k].C_OB, fine.samples[k].C_OB));
    const double rate = static_cast<double>((run.samples[k].omega_BN_B - fine.samples[k].omega_BN_B).norm());
    check.self_check_angle_series[k] = angle;
    check.self_check_angle_rad = std::fmax(check.self_check_angle_rad, angle);
    check.self_check_rate_rad_s = std::fmax(check.self_check_rate_rad_s, rate);
    energy[k] = static_cast<double>(fine.samples[k].energy);
  }
  if (fine.energy_defined) check.energy_relative_drift = relative_drift(energy);
  return run;
}

template <typename T> FirmwareErrors firmware_errors(const host::Scenario& s, const reference::ReferenceRun& ref) {
  FirmwareErrors e;
  const std::size_t n = ref.samples.size();
  e.angle_error_rad.reserve(n);
  e.rate_error_rad_s.reserve(n);
  std::vector<double> energy;
  bool energy_ok = true;
  double sum_sq = 0.0;
  const auto t0 = std::chrono::steady_clock::now();
  const host::Scalar scalar = std::is_same_v<T, float> ? host::Scalar::float32 : host::Scalar::float64;
  const FirmwareRunStatus r = run_firmware(s, scalar, [&](std::uint64_t k, const host::RunReport& report) {
    const reference::ReferenceSample& x = ref.samples[static_cast<std::size_t>(k)];
    const Vec4<Real> q(Real(report.q_OB[0]), Real(report.q_OB[1]), Real(report.q_OB[2]), Real(report.q_OB[3]));
    const Vec3<Real> w(Real(report.omega_BN_B[0]), Real(report.omega_BN_B[1]), Real(report.omega_BN_B[2]));
    const double angle = static_cast<double>(attitude_error_angle(q, x.C_OB));
    const double rate = static_cast<double>((w - x.omega_BN_B).norm());
    e.angle_error_rad.push_back(angle);
    e.rate_error_rad_s.push_back(rate);
    e.max_angle_error_rad = std::fmax(e.max_angle_error_rad, angle);
    e.max_rate_error_rad_s = std::fmax(e.max_rate_error_rad_s, rate);
    sum_sq += angle * angle;
    e.max_quaternion_norm_error = std::fmax(e.max_quaternion_norm_error, static_cast<double>(std::fabs(q.norm() - 1)));
    if (report.energy_defined) {
      energy.push_back(report.energy_J);
    } else {
      energy_ok = false;
    }
    e.steps = report.ticks;
    return true;
  });
  e.wall_time_s = seconds_since(t0);
  e.status = r.status;
  e.interrupted = r.interrupted;
  if (!e.angle_error_rad.empty()) e.rms_angle_error_rad = std::sqrt(sum_sq / static_cast<double>(e.angle_error_rad.size()));
  if (energy_ok) e.energy_relative_drift = relative_drift(energy);
  return e;
}

template FirmwareErrors firmware_errors<float>(const host::Scenario&, const reference::ReferenceRun&);
template FirmwareErrors firmware_errors<double>(const host::Scenario&, const reference::ReferenceRun&);

FirmwareErrors float_floor_errors(const host::Scenario& s, const reference::ReferenceRun& ref) {
  using Wide = long double;
  using WideState = StateVector<Wide>;
  FirmwareErrors e;
  Simulator<float> sim;  // its right-hand side, with the parameters rounded exactly as the firmware's
  e.status = sim.init(host::params_cast<float>(s.params));
  if (e.status != Status::ok) return e;
  const auto& sys = sim.dynamics();
  const auto f = [&sys](const WideState& x, Wide t, WideState& dxdt) {
    StateVector<float> k;
    sys(x.template cast<float>(), k, static_cast<float>(t));
    dxdt = k.template cast<Wide>();
  };
  const Wide dt = static_cast<Wide>(s.params.dt), t0 = static_cast<Wide>(s.params.t0);
  const std::uint64_t per = host::steps_per_output(s);
  WideState x = sim.state().template cast<Wide>();
  std::vector<double> energy;
  bool energy_ok = true;
  double sum_sq = 0.0;
  const auto t_start = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < ref.samples.size(); ++k) {
    if (k > 0 && interrupt_signal() != 0) {
      e.interrupted = true;
      break;
    }
    if (k > 0) {
      for (std::uint64_t i = 0; i < per; ++i) {
        const Wide t = t0 + static_cast<Wide>(e.steps) * dt;
        WideState k1, k2, k3, k4;
        f(x, t, k1);
        f(x + (dt / 2) * k1, t + dt / 2, k2);
        f(x + (dt / 2) * k2, t + dt / 2, k3);
        f(x + dt * k3, t + dt, k4);
        x += (dt / 6) * (k1 + 2 * k2 + 2 * k3 + k4);
        x.template head<4>() /= x.template head<4>().norm();
        ++e.steps;
      }
      if (!all_finite(x)) {
        e.status = Status::non_finite_state;
        break;
      }
    }
    const reference::ReferenceSample& r = ref.samples[k];
    const double angle = static_cast<double>(attitude_error_angle(Vec4<Real>(x.template head<4>()), r.C_OB));
    const double rate = static_cast<double>((Vec3<Real>(x.template tail<3>()) - r.omega_BN_B).norm());
    e.angle_error_rad.push_back(angle);
    e.rate_error_rad_s.push_back(rate);
    e.max_angle_error_rad = std::fmax(e.max_angle_error_rad, angle);
    e.max_rate_error_rad_s = std::fmax(e.max_rate_error_rad_s, rate);
    sum_sq += angle * angle;
    e.max_quaternion_norm_error =
        std::fmax(e.max_quaternion_norm_error, static_cast<double>(std::fabs(x.template head<4>().norm() - 1)));
    if (jacobi_integral_defined(sys)) {  // the float integral at the state rounded to float
      energy.push_back(static_cast<double>(jacobi_integral(sys, StateVector<float>(x.template cast<float>()),
                                                           static_cast<float>(t0 + static_cast<Wide>(e.steps) * dt))));
    } else {
      energy_ok = false;
    }
  }
  e.wall_time_s = seconds_since(t_start);
  if (!e.angle_error_rad.empty()) e.rms_angle_error_rad = std::sqrt(sum_sq / static_cast<double>(e.angle_error_rad.size()));
  if (energy_ok) e.energy_relative_drift = relative_drift(energy);
  return e;
}

Comparison compare_scenario(const host::Scenario& s, const reference::ReferenceOptions& options) {
  Comparison c;
  const reference::ReferenceRun ref = checked_reference(s, options, c.reference);
  for (const reference::ReferenceSample& x : ref.samples) c.t.push_back(static_cast<double>(x.t));
  c.double_run = firmware_errors<double>(s, ref);
  if (!c.double_run.interrupted) c.float_run = firmware_errors<float>(s, ref);
  if (!c.double_run.interrupted && !c.float_run.interrupted) c.float_floor = float_floor_errors(s, ref);
  return c;
}

}  // namespace attsim::cli
