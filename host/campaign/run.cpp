// run.cpp — see run.hpp.
#include "campaign/run.hpp"

#include <cstdio>

#include "attsim/core/constants.hpp"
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

RunOutcome run_scenario(const host::Scenario& s, const SettleSpec& settle, const std::atomic<bool>* stop) {
  auto none = [](const auto&) {};
  return s.run.scalar == host::Scalar::float32 ? run_scenario_as<float>(s, settle, stop, none)
                                               : run_scenario_as<double>(s, settle, stop, none);
}

}  // namespace attsim::campaign
