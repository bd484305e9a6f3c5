// igrf_agreement_test.cpp — the firmware in the IGRF-14 field (IgrfField<double, 13>, RK4, double) against
// the reference, which evaluates IGRF-14 in long double by its own code (host/reference/reference_igrf.hpp:
// explicit Legendre polynomials, inertial position from the elements, O from r × v), as `attsim compare`
// does for the dipole.
//
// The field first: the two evaluations of B_O along random orbits agree to 1e-12 of |B| (double rounding
// of the firmware's recursion), the rates to 5e-10 of ω0 |B| (the firmware's central difference, h = 1/256 s).
// Then the runs (scenarios/igrf_*.toml, one orbit and, with eddy currents, a quarter orbit; dt = 0.1 s). The bound on the attitude error is the
// firmware integrator's own error, measured here: RK4's global error at dt is (16/15)·|x(dt) − x(dt/2)|
// (Richardson, order 4), plus the double round-off floor eps · steps ≈ 1.3e-11 rad; the test allows
// twice that sum (with eddy currents plus the effect of the field rate's error, see agreement()), and
// checks that the field matters (IGRF against the dipole: > 0.1 rad apart) so that
// a wrong frame, sign or epoch in either implementation fails it.
#include <cmath>
#include <string>

#include "attsim/field/igrf_field.hpp"
#include "cli/attitude_error.hpp"
#include "cli/comparison.hpp"
#include "cli/firmware_run.hpp"
#include "reference/reference_igrf.hpp"
#include "reference/reference_model.hpp"
#include "scenario/scenario_loader.hpp"
#include "support/random_attitude.hpp"

#include "CppUTest/TestHarness.h"

using attsim::cli::FirmwareErrors;
using attsim::host::Scenario;
namespace reference = attsim::host::reference;
using Real = reference::Real;

namespace {

Scenario load(const std::string& name) {
  const attsim::host::LoadResult r = attsim::host::load_scenario_file(std::string(ATTSIM_AGREEMENT_SCENARIOS_DIR) + "/" + name);
  CHECK_TEXT(r.ok(), r.error.c_str());
  return *r.scenario;
}

/// Max attitude angle between the firmware (double) runs of a and b, report by report.
double firmware_difference(const Scenario& a, const Scenario& b) {
  const auto quaternion = [](const attsim::host::RunReport& r) {
    return attsim::Vec4<double>(r.q_OB[0], r.q_OB[1], r.q_OB[2], r.q_OB[3]);
  };
  std::vector<attsim::Vec4<double>> qa;
  attsim::cli::run_firmware(a, attsim::host::Scalar::float64, [&](std::uint64_t, const attsim::host::RunReport& r) {
    qa.push_back(quaternion(r));
    return true;
  });
  double worst = 0;
  std::size_t k = 0;
  attsim::cli::run_firmware(b, attsim::host::Scalar::float64, [&](std::uint64_t, const attsim::host::RunReport& r) {
    // The rotation angle between unit quaternions q and ±p is 4 asin(|q ∓ p| / 2) (no acos near 1).
    const attsim::Vec4<double> q = quaternion(r), p = qa[k++];
    const double d = std::fmin((q - p).norm(), (q + p).norm());
    worst = std::fmax(worst, 4.0 * std::asin(std::fmin(1.0, d / 2.0)));
    return true;
  });
  return worst;
}

/// Reports of a run, t = 0 included.
std::size_t total_reports(const Scenario& s) {
  return std::size_t(attsim::host::total_steps(s) / attsim::host::steps_per_output(s)) + 1;
}

/// The firmware's field rate against the reference's, relative to ω0 |B| (asserted in the field test).
constexpr double kRateError = 5e-10;

FirmwareErrors agreement(const std::string& name) {
  const Scenario s = load(name);
  CHECK(s.field.is_igrf());
  // The field matters: the same run in the aligned dipole ends far away.
  Scenario dipole = s;
  dipole.field.model = attsim::host::FieldModel::dipole;
  const double field_effect = firmware_difference(s, dipole);
  CHECK(field_effect > 0.1);
  // RK4's own error at dt, by Richardson from dt and dt/2.
  Scenario half = s;
  half.params.dt = s.params.dt / 2;
  const double rk4 = 16.0 / 15.0 * firmware_difference(s, half);
  const double floor = 2.2e-16 * double(attsim::host::total_steps(s));
  // With eddy currents the firmware's field rate (a central difference) enters the torque, which is linear
  // in M dB_B/dt: a relative error ε of the rate acts at most like a relative change ε of the coefficient.
  // The run's sensitivity to that change is measured (coefficient × (1 + 1e-6)) and scaled to kRateError.
  double rate_term = 0.0;
  if (s.passive.eddy.enabled) {
    Scenario stronger = s;
    stronger.passive.eddy.M *= 1.0 + 1e-6;
    rate_term = firmware_difference(s, stronger) / 1e-6 * kRateError;
    Scenario without = s;
    without.passive.eddy.enabled = false;
    const double eddy_effect = firmware_difference(s, without);
    UT_PRINT(StringFromFormat("measured: eddy currents move the attitude by %.3e rad", eddy_effect).asCharString());
    CHECK(eddy_effect > 1e4 * 2.0 * (rk4 + floor + rate_term));  // the rate-driven torque is tested
  }
  const double bound = 2.0 * (rk4 + floor + rate_term);

  attsim::cli::ReferenceCheck check;
  reference::ReferenceOptions o;
  o.tolerance = 1e-17L;
  const reference::ReferenceRun ref = attsim::cli::checked_reference(s, o, check);
  CHECK(check.self_check_angle_rad < 1e-12);
  const FirmwareErrors e = attsim::cli::firmware_errors<double>(s, ref);
  CHECK(e.status == attsim::Status::ok);
  CHECK_EQUAL(total_reports(s), e.angle_error_rad.size());
  UT_PRINT(StringFromFormat("measured: %s: max angle error %.3e rad; bound %.3e rad (RK4 estimate %.3e, floor %.3e, "
                            "field rate %.3e); reference self-check %.3e rad; IGRF vs dipole %.3e rad",
                            name.c_str(), e.max_angle_error_rad, bound, rk4, floor, rate_term, check.self_check_angle_rad,
                            field_effect)
               .asCharString());
  CHECK(e.max_angle_error_rad <= bound);
  return e;
}

}  // namespace

TEST_GROUP(IgrfReferenceField){};

TEST(IgrfReferenceField, TheReferenceFieldAndItsRateAreTheFirmwares) {
  attsim::test::Random rng(2026);
  double worst_B = 0, worst_rate = 0;
  for (int k = 0; k < 200; ++k) {
    attsim::CircularOrbit<double> orbit;
    orbit.radius = rng.uniform(6.7e6, 7.6e6);
    orbit.inclination = rng.uniform(0.0, M_PI);
    attsim::IgrfFieldParams<double> p;
    p.raan = rng.uniform(0.0, 2 * M_PI);
    p.epoch = rng.uniform(1900.0, 2030.0);
    p.era_at_epoch = rng.uniform(0.0, 2 * M_PI);
    attsim::IgrfField<double, 13> fw;
    fw.set(p, orbit);
    const reference::ReferenceIgrf<Real> ref(13, Real(p.epoch), Real(orbit.radius), Real(orbit.inclination), Real(p.raan),
                                             Real(p.era_at_epoch));
    const double u0 = rng.uniform(-M_PI, M_PI), w0 = orbit.rate(), t = rng.uniform(0.0, 1e5);
    attsim::Vec3<double> B, dB;
    fw.orbital_and_rate(u0 + w0 * t, t, w0, B, dB);
    const auto Br = ref.orbital(Real(u0) + Real(w0) * Real(t), Real(t));
    const auto dBr = ref.orbital_rate(Real(u0), Real(w0), Real(t));
    double eB = 0, eR = 0;
    for (int i = 0; i < 3; ++i) {
      eB = std::fmax(eB, std::fabs(B(i) - double(Br[std::size_t(i)])));
      eR = std::fmax(eR, std::fabs(dB(i) - double(dBr[std::size_t(i)])));
    }
    worst_B = std::fmax(worst_B, eB / B.norm());
    worst_rate = std::fmax(worst_rate, eR / (w0 * B.norm()));
  }
  UT_PRINT(StringFromFormat("measured: B_O %.3e of |B|, dB_O/dt %.3e of w0 |B|", worst_B, worst_rate).asCharString());
  CHECK(worst_B < 1e-12);
  CHECK(worst_rate < kRateError);
}

TEST_GROUP(IgrfFirmwareAgreesWithReference){};

TEST(IgrfFirmwareAgreesWithReference, AllTorquesOnAnInclinedOrbit) { agreement("igrf_all_inclined.toml"); }

TEST(IgrfFirmwareAgreesWithReference, EddyCurrentsReadTheFieldsRate) {
  const FirmwareErrors e = agreement("igrf_eddy.toml");
  CHECK(!e.energy_relative_drift.has_value());  // E is not an integral here
}
