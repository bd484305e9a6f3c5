// torque_free_test.cpp — the reference against the closed-form motion of a free asymmetric body.
//
// Euler's equations with no torque (Landau & Lifshitz, Mechanics §37), A < B < C and M² > 2 E B:
//   p = sqrt((2EC − M²) / (A (C − A))) cn τ,  q = sqrt((2EC − M²) / (B (C − B))) sn τ,
//   r = sqrt((M² − 2EA) / (C (C − A))) dn τ,  τ = t sqrt((C − B)(M² − 2EA) / (A B C)),
//   k² = (B − A)(2EC − M²) / ((C − B)(M² − 2EA)),
// which starts at (p0, 0, r0). The attitude is checked through the angular momentum: fixed in N, so in
// the orbital frame (which turns at ω0 about Y relative to N) H_O(t) = R_Y(−ω0 t) H_O(0).
// Jacobi functions from Boost.Math in long double; the reference at tolerance 1e-18.
#include <cmath>
#include <vector>

#include <boost/math/special_functions/jacobi_elliptic.hpp>

#include "reference/reference_propagator.hpp"

#include "CppUTest/TestHarness.h"

using attsim::host::reference::ReferenceOptions;
using attsim::host::reference::ReferenceRun;
using attsim::host::reference::Real;
using attsim::host::reference::propagate_reference;

namespace {

struct FreeBody {
  Real A, B, C;   // [kg m^2]
  Real p0, r0;    // [rad/s] initial rates about x and z (q0 = 0)

  Real two_E() const { return A * p0 * p0 + C * r0 * r0; }
  Real M2() const { return A * A * p0 * p0 + C * C * r0 * r0; }
  Real k() const { return std::sqrt((B - A) * (two_E() * C - M2()) / ((C - B) * (M2() - two_E() * A))); }
  Real tau_rate() const { return std::sqrt((C - B) * (M2() - two_E() * A) / (A * B * C)); }

  /// omega_BN_B [rad/s] at time t [s].
  attsim::Vec3<Real> rate(Real t) const {
    Real cn = 0, dn = 0;
    const Real sn = boost::math::jacobi_elliptic(k(), tau_rate() * t, &cn, &dn);
    return attsim::Vec3<Real>(std::sqrt((two_E() * C - M2()) / (A * (C - A))) * cn,
                              std::sqrt((two_E() * C - M2()) / (B * (C - B))) * sn,
                              std::sqrt((M2() - two_E() * A) / (C * (C - A))) * dn);
  }
};

attsim::SimulatorParams<double> free_body_params(const FreeBody& b) {
  attsim::SimulatorParams<double> p;
  p.inertia = attsim::Vec3<double>(double(b.A), double(b.B), double(b.C));
  p.gravity_gradient.enabled = false;
  p.q_OB = attsim::Vec4<double>(0.9, 0.1, -0.3, 0.2);  // any attitude; normalised by the reference
  p.omega_BN_B = attsim::Vec3<double>(double(b.p0), 0.0, double(b.r0));
  return p;
}

std::vector<Real> every(Real step, Real end) {
  std::vector<Real> t;
  for (Real x = 0; x <= end; x += step) t.push_back(x);
  return t;
}

}  // namespace

TEST_GROUP(ReferenceTorqueFree){};

TEST(ReferenceTorqueFree, RatesFollowTheJacobiEllipticSolutionTo1e14) {
  // The closed form takes the double values the reference starts from (0.02 as a double is not 0.02L;
  // the difference, 1e-17, would show as a phase drift of that order per radian).
  const FreeBody b{Real(0.02), Real(0.03), Real(0.04), Real(0.0625), Real(0.125)};
  CHECK(b.M2() > b.two_E() * b.B);  // the branch of the formulas above
  const attsim::SimulatorParams<double> p = free_body_params(b);
  ReferenceOptions o;
  o.tolerance = 1e-18L;
  // About 22 periods of the rates (4 K(k) / tau_rate ≈ 90 s).
  const ReferenceRun run = propagate_reference(p, every(5, 2000), o);
  Real worst = 0;
  for (const auto& s : run.samples) {
    const Real err = (s.omega_BN_B - b.rate(s.t)).norm() / b.rate(s.t).norm();
    worst = std::fmax(worst, err);
  }
  UT_PRINT(StringFromFormat("measured: max relative rate error %.3e", double(worst)).asCharString());
  DOUBLES_EQUAL(0.0, double(worst), 1e-14);
  // The test is not vacuous: the rates do change by order one over the run.
  CHECK(double((run.samples[3].omega_BN_B - run.samples[0].omega_BN_B).norm()) > 1e-2);
}

TEST(ReferenceTorqueFree, AngularMomentumStaysFixedInInertialSpaceTo1e14) {
  const FreeBody b{Real(0.02), Real(0.03), Real(0.04), Real(0.0625), Real(0.125)};
  const attsim::SimulatorParams<double> p = free_body_params(b);
  const Real w0 = std::sqrt(Real(p.orbit.mu) / (Real(p.orbit.radius) * Real(p.orbit.radius) * Real(p.orbit.radius)));
  ReferenceOptions o;
  o.tolerance = 1e-18L;
  const ReferenceRun run = propagate_reference(p, every(50, 6000), o);  // about one orbit
  const attsim::Vec3<Real> J(b.A, b.B, b.C);
  const auto H_O = [&](const attsim::host::reference::ReferenceSample& s) {
    return attsim::Vec3<Real>(s.C_OB * J.cwiseProduct(s.omega_BN_B));
  };
  const attsim::Vec3<Real> H0 = H_O(run.samples.front());
  Real worst = 0;
  for (const auto& s : run.samples) {
    const Real a = -w0 * s.t;  // R_Y(a) v = (cos a v_x + sin a v_z, v_y, −sin a v_x + cos a v_z)
    const attsim::Vec3<Real> expected(std::cos(a) * H0(0) + std::sin(a) * H0(2), H0(1),
                                      -std::sin(a) * H0(0) + std::cos(a) * H0(2));
    worst = std::fmax(worst, (H_O(s) - expected).norm() / H0.norm());
  }
  UT_PRINT(StringFromFormat("measured: max relative angular momentum error %.3e", double(worst)).asCharString());
  DOUBLES_EQUAL(0.0, double(worst), 1e-14);
  // Over an orbit the orbital frame turns a full circle: H_O does move.
  CHECK(double((H_O(run.samples[30]) - H0).norm() / H0.norm()) > 0.5);
}
