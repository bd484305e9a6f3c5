// reference_propagator.cpp — see reference_propagator.hpp.
#include "reference/reference_propagator.hpp"

#include <chrono>

#include <boost/numeric/odeint.hpp>

#include "reference/reference_model.hpp"

namespace attsim::host::reference {
namespace {

namespace odeint = boost::numeric::odeint;
using StateR = State<Real>;
using Stepper = odeint::runge_kutta_fehlberg78<StateR, Real, StateR, Real>;
using Controlled = odeint::controlled_runge_kutta<Stepper>;
using ErrorChecker = Controlled::error_checker_type;

/// The model with a count of its evaluations.
struct CountingSystem {
  const ReferenceModel<Real>* model;
  std::size_t* evaluations;
  void operator()(const StateR& s, StateR& ds, Real t) const {
    ++*evaluations;
    (*model)(s, ds, t);
  }
};

ReferenceSample sample_of(const ReferenceModel<Real>& m, const StateR& s, Real t) {
  ReferenceSample r;
  r.t = t;
  for (Eigen::Index i = 0; i < 3; ++i)
    for (Eigen::Index j = 0; j < 3; ++j) r.C_OB(i, j) = s[static_cast<std::size_t>(3 * i + j)];
  const Vec<Real> w = m.rate(s);
  r.omega_BN_B = Vec3<Real>(w[0], w[1], w[2]);
  r.energy = m.jacobi(s, t);
  for (std::size_t k = 0; k < m.n_rods; ++k) r.rod_B[k] = m.rod_flux(s, k);
  return r;
}

/// Advances s from t_from to t_to (> t_from) under model m, sampling at the times of [k, end) that are
/// in (t_from, t_to]; returns the index of the first time not sampled.
std::size_t advance(const ReferenceModel<Real>& m, StateR& s, Real t_from, Real t_to, const std::vector<Real>& times,
                    std::size_t k, const ReferenceOptions& options, ReferenceRun& run) {
  std::vector<Real> t_obs{t_from};
  std::vector<bool> reported{false};
  for (; k < times.size() && times[k] <= t_to; ++k) {
    if (times[k] <= t_from) continue;  // only where t_from is a report time already sampled
    t_obs.push_back(times[k]);
    reported.push_back(true);
  }
  if (t_obs.back() < t_to) {
    t_obs.push_back(t_to);
    reported.push_back(false);
  }
  CountingSystem sys{&m, &run.evaluations};
  Controlled stepper{ErrorChecker(options.tolerance, options.tolerance)};
  std::size_t i = 0;
  run.steps += odeint::integrate_times(stepper, sys, s, t_obs.begin(), t_obs.end(), options.initial_step,
                                       [&](const StateR& x, Real t) {
                                         if (reported[i++]) run.samples.push_back(sample_of(m, x, t));
                                       });
  return k;
}

void finish(ReferenceRun& run) {
  for (const ReferenceSample& r : run.samples) {
    Dcm<Real> a{};
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) a[i][j] = r.C_OB(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
    const Real e = orthonormality_error(a);
    if (e > run.max_orthonormality_error) run.max_orthonormality_error = e;
  }
}

}  // namespace

ReferenceRun propagate_reference_commanded(const SimulatorParams<double>& p, const std::vector<ReferenceCommand>& commands,
                                           const std::vector<Real>& times, const ReferenceOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ReferenceModel<Real> model = ReferenceModel<Real>::from_params(p);
  ReferenceRun run;
  run.energy_defined = false;  // commands are inputs: E is not an integral of the run as a whole
  run.samples.reserve(times.size());
  StateR s = model.initial_state(p);
  const Real t0 = Real(p.t0);
  std::size_t k = 0;
  for (; k < times.size() && times[k] <= t0; ++k) run.samples.push_back(sample_of(model, s, times[k]));
  const Real t_last = times.empty() ? t0 : times.back();
  Real t = t0;
  for (std::size_t c = 0; c <= commands.size() && t < t_last; ++c) {
    // Segment c: from t (the previous command's time, or t0) to the next command's time, or the end.
    const Real t_to = c < commands.size() ? (commands[c].t < t_last ? commands[c].t : t_last) : t_last;
    if (t_to > t) k = advance(model, s, t, t_to, times, k, options, run);
    t = t_to > t ? t_to : t;
    if (c < commands.size()) {
      for (std::size_t i = 0; i < 3; ++i) {
        const Eigen::Index e = static_cast<Eigen::Index>(i);
        model.m_command[i] = commands[c].m_B(e);
        model.tau_command[i] = commands[c].tau_B(e);
      }
    }
  }
  finish(run);
  run.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

static_assert(std::tuple_size<StateR>::value == 20, "propagate_reference's declaration spells the state size");

ReferenceRun propagate_reference(const SimulatorParams<double>& p, const std::vector<Real>& times,
                                 const ReferenceOptions& options) {
  const ReferenceModel<Real> model = ReferenceModel<Real>::from_params(p);
  return propagate_reference(model, model.initial_state(p), Real(p.t0), times, options);
}

ReferenceRun propagate_reference(const SimulatorParams<double>& p, const HysteresisRods<double>& rods,
                                 const EddyCurrentDamping<double>& eddy, const std::vector<Real>& times,
                                 const ReferenceOptions& options) {
  return propagate_reference(p, rods, eddy, nullptr, times, options);
}

ReferenceRun propagate_reference(const SimulatorParams<double>& p, const HysteresisRods<double>& rods,
                                 const EddyCurrentDamping<double>& eddy, const IgrfFieldParams<double>* igrf,
                                 const std::vector<Real>& times, const ReferenceOptions& options) {
  ReferenceModel<Real> model = ReferenceModel<Real>::from_params(p);
  if (igrf) model.set_igrf(p, *igrf);
  std::array<Real, max_rods> B0{};
  std::array<bool, max_rods> has_B0{};
  if (rods.enabled) {
    for (int i = 0; i < rods.count && i < int(max_rods); ++i) {
      const HysteresisRod<double>& r = rods.rods[i];
      model.add_rod(ReferenceRod<Real>::make({Real(r.axis_B(0)), Real(r.axis_B(1)), Real(r.axis_B(2))}, Real(r.volume),
                                             Real(r.coercivity), Real(r.remanence), Real(r.saturation)));
      B0[std::size_t(i)] = Real(r.initial_flux_density);
      has_B0[std::size_t(i)] = r.has_initial_flux_density;
    }
  }
  if (eddy.enabled) {
    model.eddy = true;
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) model.M_eddy[i][j] = Real(eddy.M(Eigen::Index(i), Eigen::Index(j)));
  }
  StateR s0 = model.initial_state(p);
  model.set_initial_flux(s0, B0, has_B0);
  return propagate_reference(model, s0, Real(p.t0), times, options);
}

ReferenceRun propagate_reference(const ReferenceModel<Real>& model, const StateR& s0, Real t0,
                                 const std::vector<Real>& times, const ReferenceOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ReferenceRun run;
  run.energy_defined = model.jacobi_defined();
  run.n_rods = model.n_rods;
  run.samples.reserve(times.size());
  StateR s = s0;  // the state at t0; the field runs on absolute time
  std::size_t k = 0;
  // Times at t0 are observed from the initial state directly (integrate_times starts there too).
  for (; k < times.size() && times[k] <= t0; ++k) run.samples.push_back(sample_of(model, s, times[k]));
  if (k < times.size()) {
    std::vector<Real> t_obs;
    t_obs.reserve(times.size() - k + 1);
    t_obs.push_back(t0);
    t_obs.insert(t_obs.end(), times.begin() + static_cast<std::ptrdiff_t>(k), times.end());
    CountingSystem sys{&model, &run.evaluations};
    Controlled stepper{ErrorChecker(options.tolerance, options.tolerance)};
    bool first = true;
    run.steps = odeint::integrate_times(stepper, sys, s, t_obs.begin(), t_obs.end(), options.initial_step,
                                        [&](const StateR& x, Real t) {
                                          if (first) {  // the t0 entry added above
                                            first = false;
                                            return;
                                          }
                                          run.samples.push_back(sample_of(model, x, t));
                                        });
  }
  finish(run);
  run.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace attsim::host::reference
