// firmware_agreement_test.cpp — the firmware RK4 (quaternion, double) and the independent reference
// (direction cosines, long double) agree to 1e-9 rad with each torque alone and with all of them.
//
// The scenarios are the files in scenarios/ (one orbit, 5680 s, of a triaxial body started 20° off
// the orbital frame and tumbling slowly, dt = 0.1 s). Why 1e-9 rad is within RK4's reach there: RK4's
// global error grows like T · |ω|^5 · dt^4 and with rates below ~0.01 rad/s over 56,800 steps it is
// below 1e-12 rad; the double round-off floor is about eps · N ≈ 1.3e-11 rad. `attsim compare` on each
// file prints its figures (docs/verification.md): at most 9e-12 rad, two orders below the bound.
// (A stronger magnet, 0.05 A m², makes the tumbling sensitive enough that round-off is amplified to
// 8e-10 rad and halving dt no longer helps: such a scenario would not test the physics.)
// Each scenario is also checked to be sensitive: its torques move the attitude by more than 0.1 rad
// from the torque-free motion, so a wrong sign or factor in either implementation exceeds the bound.
#include <cmath>
#include <string>

#include "cli/attitude_error.hpp"
#include "cli/comparison.hpp"
#include "scenario/scenario_loader.hpp"

#include "CppUTest/TestHarness.h"

using attsim::cli::FirmwareErrors;
using attsim::host::Scenario;
namespace reference = attsim::host::reference;

namespace {

Scenario load(const std::string& name) {
  const attsim::host::LoadResult r = attsim::host::load_scenario_file(std::string(ATTSIM_AGREEMENT_SCENARIOS_DIR) + "/" + name);
  CHECK_TEXT(r.ok(), r.error.c_str());
  return *r.scenario;
}

/// The same scenario with every torque off.
Scenario torque_free(Scenario s) {
  s.params.gravity_gradient.enabled = false;
  s.params.magnet.enabled = false;
  s.params.shell.enabled = false;
  s.params.aero.enabled = false;
  return s;
}

/// Max attitude angle between the reference runs of two scenarios (how much the torques matter).
double reference_difference(const Scenario& a, const Scenario& b) {
  const std::vector<reference::Real> t = attsim::cli::report_times(a);
  const reference::ReferenceRun ra = reference::propagate_reference(a.params, t);
  const reference::ReferenceRun rb = reference::propagate_reference(b.params, t);
  double worst = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    worst = std::fmax(worst, double(attsim::cli::attitude_error_angle(ra.samples[k].C_OB, rb.samples[k].C_OB)));
  }
  return worst;
}

/// Firmware double against the reference (whose self-check must be far below the bound).
FirmwareErrors agreement(const Scenario& s, const std::string& name) {
  CHECK(reference_difference(s, torque_free(s)) > 0.1);
  attsim::cli::ReferenceCheck check;
  reference::ReferenceOptions o;
  o.tolerance = 1e-17L;
  const reference::ReferenceRun ref = attsim::cli::checked_reference(s, o, check);
  CHECK(check.self_check_angle_rad < 1e-12);
  const FirmwareErrors e = attsim::cli::firmware_errors<double>(s, ref);
  CHECK(e.status == attsim::Status::ok);
  CHECK_EQUAL(143u, e.angle_error_rad.size());  // 5680 s / 40 s + 1
  UT_PRINT(StringFromFormat("measured: %s: max angle error %.3e rad, reference self-check %.3e rad", name.c_str(),
                            e.max_angle_error_rad, check.self_check_angle_rad)
               .asCharString());
  DOUBLES_EQUAL(0.0, e.max_angle_error_rad, 1e-9);
  DOUBLES_EQUAL(0.0, e.max_rate_error_rad_s, 1e-11);
  return e;
}

FirmwareErrors agreement(const std::string& name) { return agreement(load(name), name); }

}  // namespace

TEST_GROUP(FirmwareAgreesWithReference){};

TEST(FirmwareAgreesWithReference, GravityGradientAlone) { agreement("gravity_gradient.toml"); }

TEST(FirmwareAgreesWithReference, PermanentDipoleAloneOnAnInclinedOrbit) { agreement("magnet.toml"); }

TEST(FirmwareAgreesWithReference, InducedMagnetizationAloneOnAnInclinedOrbit) { agreement("shell.toml"); }

TEST(FirmwareAgreesWithReference, DragAlone) { agreement("aero.toml"); }

TEST(FirmwareAgreesWithReference, AllTorquesOnAnInclinedOrbit) { agreement("all_inclined.toml"); }

/// Max attitude angle between two reference runs, report by report (each at its own report times).
double reference_difference_by_report(const Scenario& a, const Scenario& b) {
  const reference::ReferenceRun ra = reference::propagate_reference(a.params, attsim::cli::report_times(a));
  const reference::ReferenceRun rb = reference::propagate_reference(b.params, attsim::cli::report_times(b));
  double worst = 0;
  for (std::size_t k = 0; k < ra.samples.size() && k < rb.samples.size(); ++k)
    worst = std::fmax(worst, double(attsim::cli::attitude_error_angle(ra.samples[k].C_OB, rb.samples[k].C_OB)));
  return worst;
}

// arg_latitude0 is u at t = 0 and both clocks are absolute (t = t0 + k dt). Started at t0 = 1500 s, the
// inclined orbit's field is about a quarter orbit further on than at t0 = 0, which moves the attitude
// by far more than the bound, so an implementation that ignored t0 (or took u0 at t0) would fail the
// agreement; the reference's own reading is checked too: starting at t0 with u0 is the motion that
// starts at 0 with u0 + ω0 t0 (the field then passes through the same u at the same elapsed time).
TEST(FirmwareAgreesWithReference, AllTorquesOnAnInclinedOrbitStartedAtANonZeroTime) {
  const Scenario at_zero = load("all_inclined.toml");
  Scenario late = at_zero;
  late.params.t0 = 1500.0;
  const double phase_effect = reference_difference_by_report(late, at_zero);
  UT_PRINT(StringFromFormat("measured: t0 = 1500 s against t0 = 0: %.3e rad apart", phase_effect).asCharString());
  CHECK(phase_effect > 0.1);

  Scenario shifted = late;
  shifted.params.t0 = 0.0;
  shifted.params.orbit.arg_latitude0 += late.params.orbit.rate() * late.params.t0;
  DOUBLES_EQUAL(0.0, reference_difference_by_report(late, shifted), 1e-10);

  agreement(late, "all_inclined.toml at t0 = 1500 s");
}

TEST(FirmwareAgreesWithReference, AllTorquesOnAnEquatorialOrbitAlsoKeepTheJacobiIntegral) {
  const FirmwareErrors e = agreement("all_equatorial.toml");
  CHECK(e.energy_relative_drift.has_value());
  DOUBLES_EQUAL(0.0, *e.energy_relative_drift, 1e-10);
}
