// pitch_libration_test.cpp — the reference's planar pitch libration period against the closed form.
//
// With yaw and roll zero (C_OB = R_Y(α), body y along the orbit normal) and gravity gradient alone,
// docs/model.md §2 and §4 give Ẑ_B = (−sin α, 0, cos α), ω_rel = (0, α̇, 0) and
//   B α̈ = M_y = 3 ω0² (A − C) a33 a31 = −(3/2) ω0² (A − C) sin 2α,
// a pendulum in θ = 2α with Ω² = 3 ω0² (A − C) / B. Released at rest (relative to O) at α = α_m, its
// period is T = 4 K(k) / Ω with k = sin(θ_m / 2) = sin α_m (K the complete elliptic integral of the
// first kind). The test finds the reference's zero crossings of α by Newton's method on its output
// (dα/dt = ω_y − ω0) and compares their spacing, T/2, with the closed form.
#include <cmath>
#include <vector>

#include <boost/math/special_functions/ellint_1.hpp>

#include "attsim/math/angles.hpp"
#include "attsim/math/quaternion.hpp"
#include "reference/reference_propagator.hpp"

#include "CppUTest/TestHarness.h"

using attsim::host::reference::ReferenceOptions;
using attsim::host::reference::ReferenceSample;
using attsim::host::reference::Real;
using attsim::host::reference::propagate_reference;

namespace {

attsim::SimulatorParams<double> pitch_params(double alpha_m_deg) {
  attsim::SimulatorParams<double> p;
  p.inertia = attsim::Vec3<double>(0.03, 0.025, 0.01);  // A > C: α = 0 is stable
  p.gravity_gradient.enabled = true;
  const double a = alpha_m_deg * M_PI / 180.0;
  // q_OB of a rotation by α about Y, written directly.
  p.q_OB = attsim::Vec4<double>(std::cos(a / 2), 0.0, std::sin(a / 2), 0.0);
  p.omega_BN_B = attsim::Vec3<double>(0.0, p.orbit.rate(), 0.0);  // at rest in O: ω = ω0 Ŷ_B = ω0 ŷ
  return p;
}

Real omega0(const attsim::SimulatorParams<double>& p) {
  const Real R = Real(p.orbit.radius);
  return std::sqrt(Real(p.orbit.mu) / (R * R * R));
}

/// Pitch α from the planar DCM (a11 = cos α, a13 = sin α), and its rate ω_y − ω0.
Real pitch(const ReferenceSample& s) { return std::atan2(s.C_OB(0, 2), s.C_OB(0, 0)); }

/// The reference state at time t.
ReferenceSample at(const attsim::SimulatorParams<double>& p, Real t) {
  ReferenceOptions o;
  o.tolerance = 1e-18L;
  return propagate_reference(p, {t}, o).samples.front();
}

/// A zero of α(t) near t by Newton's method.
Real zero_crossing(const attsim::SimulatorParams<double>& p, Real t) {
  const Real w0 = omega0(p);
  for (int i = 0; i < 8; ++i) {
    const ReferenceSample s = at(p, t);
    const Real step = pitch(s) / (s.omega_BN_B(1) - w0);
    t -= step;
    if (std::fabs(step) < 1e-13L * t) break;
  }
  return t;
}

}  // namespace

TEST_GROUP(ReferencePitchLibration){};

TEST(ReferencePitchLibration, PeriodMatchesTheCompleteEllipticIntegralTo1e10) {
  for (const double amplitude_deg : {2.0, 30.0, 60.0, 85.0}) {
    const attsim::SimulatorParams<double> p = pitch_params(amplitude_deg);
    const Real w0 = omega0(p);
    const Real A = Real(p.inertia(0)), B = Real(p.inertia(1)), C = Real(p.inertia(2));
    const Real Omega = std::sqrt(3 * w0 * w0 * (A - C) / B);
    // The quaternion's own angle (in double) is the amplitude the reference starts from.
    const Real alpha_m = 2 * std::atan2(Real(p.q_OB(2)), Real(p.q_OB(0)));
    const Real T = 4 * boost::math::ellint_1(std::sin(alpha_m)) / Omega;
    const Real t1 = zero_crossing(p, T / 4);
    const Real t2 = zero_crossing(p, 3 * T / 4);
    const Real t3 = zero_crossing(p, 5 * T / 4);
    const Real half_period = (t3 - t1) / 2;  // mean of two half periods
    UT_PRINT(StringFromFormat("measured: amplitude %4.1f deg, T = %.6f s, relative period error %.3e",
                              amplitude_deg, double(T), double((2 * half_period - T) / T))
                 .asCharString());
    DOUBLES_EQUAL_TEXT(0.0, double((2 * half_period - T) / T), 1e-10, "period");
    DOUBLES_EQUAL_TEXT(0.0, double((t2 - t1 - T / 2) / T), 1e-10, "half period");
    // And the motion really is a libration of that amplitude: at T/2 the pitch is −α_m.
    DOUBLES_EQUAL(double(-alpha_m), double(pitch(at(p, T / 2))), 1e-10);
  }
}

TEST(ReferencePitchLibration, ThePeriodDependsOnTheAmplitudeAsTheEllipticIntegralSays) {
  // A guard on the test itself: between 2° and 85° the period grows by more than 1.5× (so a linear
  // pendulum or a wrong stiffness would fail the comparison above).
  const Real T2 = 4 * boost::math::ellint_1(std::sin(Real(2) * Real(M_PI) / 180));
  const Real T85 = 4 * boost::math::ellint_1(std::sin(Real(85) * Real(M_PI) / 180));
  CHECK(double(T85 / T2) > 1.5);
}
