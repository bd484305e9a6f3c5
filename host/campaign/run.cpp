// run.cpp — see run.hpp.
#include "campaign/run.hpp"

#include <cstdio>

#include "attsim/core/constants.hpp"
#include "attsim/sim/simulator.hpp"
#include "scenario/scenario_simulator.hpp"
#include "scenario/step_span.hpp"
#include "status_message.hpp"

namespace attsim::campaign {

const char* run_status_name(RunStatus s) noexcept {
  switch (s) {
    case RunStatus::ok: return "ok";
    case RunStatus::invalid: return "invalid";
    case RunStatus::firmware_error: return "firmware_error";
    case RunStatus::interrupted: return "interrupted";
  }
  return "?";
}

host::SettleCriterion settle_criterion(const SettleSpec& spec, const SimulatorParams<double>& p) {
  host::SettleCriterion c = host::default_settle_criterion(p);
  if (spec.body_axis_B) c.body_axis_B = *spec.body_axis_B;
  if (spec.target_O) {
    c.target_is_field = false;
    c.target_O = *spec.target_O;
  }
  if (spec.threshold_deg) c.threshold_rad = *spec.threshold_deg * Constants<double>::pi / 180.0;
  if (spec.window_s) c.window_s = *spec.window_s;
  return c;
}

void EnergyDrift::add(bool defined, double e) noexcept {
  if (!defined) {
    defined_ = false;
    return;
  }
  if (first_) {
    e0_ = e;
    first_ = false;
  }
  worst_ = std::fmax(worst_, std::fabs(e - e0_) / std::fmax(std::fabs(e0_), 2.2250738585072014e-308));
}

std::optional<double> EnergyDrift::drift() const noexcept {
  return defined_ && !first_ ? std::optional<double>(worst_) : std::nullopt;
}

RunOutcome& firmware_failure(RunOutcome& out, Status s, double t_s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, " at t = %.9g s", t_s);
  out.status = RunStatus::firmware_error;
  out.detail = std::string(host::status_message(s)) + " (" + status_name(s) + ")" + buf;
  return out;
}

namespace {

/// run_scenario on simulator type Sim.
template <typename Sim>
RunOutcome run_with(const host::Scenario& s, const SettleSpec& settle, const StopRequest& stop,
                    const ReportObserver& observe) {
  RunOutcome out;
  Sim sim;
  const Status init = host::init_from(sim, s);
  if (init != Status::ok) return firmware_failure(out, init, 0.0);
  const host::SettleCriterion criterion = settle_criterion(settle, s.params);
  host::SettleTracker tracker(criterion);
  EnergyDrift energy;
  const std::uint64_t per = host::steps_per_output(s);
  const std::uint64_t reports = host::total_steps(s) / per;
  for (std::uint64_t k = 0;; ++k) {
    const host::RunReport r = host::report_of(sim);
    if (observe) observe(r);
    tracker.add(r.t_s, host::settle_angle_rad(criterion, r.C_OB, r.B_B), r.rate_BO_rad_s,
                host::rotation_to_field_rad(r.omega_BN_B, r.B_B));
    energy.add(r.energy_defined, r.energy_J);
    if (k == reports || (settle.stop_when_settled && tracker.settled_for_window())) break;
    const host::SpanResult span = host::step_span(sim, per, [&stop] { return stop && stop(); });
    out.steps += span.steps;
    if (span.stopped) {
      out.status = RunStatus::interrupted;
      return out;
    }
    if (span.status != Status::ok) return firmware_failure(out, span.status, double(sim.time()));
  }
  out.settle = tracker.metrics();
  out.energy_drift = energy.drift();
  return out;
}

template <typename T>
RunOutcome run_as(const host::Scenario& s, const SettleSpec& settle, const StopRequest& stop,
                  const ReportObserver& observe) {
  return host::with_scenario_simulator<T>(
      s, [&](auto tag) { return run_with<typename decltype(tag)::type>(s, settle, stop, observe); });
}

}  // namespace

RunOutcome run_scenario(const host::Scenario& s, const SettleSpec& settle, const StopRequest& stop,
                        const ReportObserver& observe) {
  return s.run.scalar == host::Scalar::float32 ? run_as<float>(s, settle, stop, observe)
                                               : run_as<double>(s, settle, stop, observe);
}

}  // namespace attsim::campaign
