// compensated_sum_test.cpp — the compensated state update keeps increments that plain summation loses.
//
// Each case is built so that rounding x + dx to the state's precision provably returns x unchanged
// (checked as a premise), while the exact sum, computed in long double, moves. A build in which the
// compensation is folded away (reassociation, -ffast-math) behaves like plain summation and fails here.
#include <cmath>
#include <cstdint>
#include <limits>

#include "attsim/integrators/compensated_sum.hpp"
#include "attsim/sim/simulator.hpp"

#include "CppUTest/TestHarness.h"

namespace {

// A body spinning about its principal z axis at w [rad/s] with no torque and a non-rotating orbital
// frame (μ so small that ω0 is 0 in T): ω stays (0, 0, w) exactly (ω × Jω = 0) and the attitude turns
// about z at w, so q_OB(t) = (cos θ/2, 0, 0, sin θ/2) with θ = θ0 + w t (a closed form).
template <typename T> attsim::SimulatorParams<T> slow_spin(T w, long double theta0) {
  attsim::SimulatorParams<T> p;
  p.gravity_gradient.enabled = false;
  p.orbit.mu = std::numeric_limits<T>::denorm_min();
  p.omega_BN_B = attsim::Vec3<T>(T(0), T(0), w);
  p.q_OB = attsim::Vec4<T>(static_cast<T>(std::cos(theta0 / 2)), T(0), T(0), static_cast<T>(std::sin(theta0 / 2)));
  p.dt = T(0.1);
  return p;
}

// Rotation angle about z [rad] of a quaternion (w, 0, 0, z), in long double.
template <typename T> long double z_angle(const attsim::Vec4<T>& q) {
  return 2 * std::atan2(static_cast<long double>(q(3)), static_cast<long double>(q(0)));
}

// Steps the slow spin `steps` times and returns |θ − (θ0 + w t)| [rad]; `lost` is set when the plain
// RK4 step of the same right-hand side returns the initial state bit for bit (the premise).
template <typename T> long double slow_spin_error(T w, std::uint32_t steps, bool& lost) {
  const long double theta0 = 1.5707963267948966L;  // π/2: q_w = q_z ≈ 0.707, both far from zero
  const attsim::SimulatorParams<T> p = slow_spin<T>(w, theta0);
  attsim::Simulator<T> sim;
  CHECK(sim.init(p) == attsim::Status::ok);
  CHECK(sim.dynamics().omega0 == T(0));
  attsim::Rk4<attsim::StateVector<T>> plain;
  attsim::StateVector<T> x_plain;
  plain.step(sim.dynamics(), sim.state(), sim.time(), p.dt, x_plain);
  lost = x_plain == sim.state();
  CHECK(sim.step(steps) == attsim::Status::ok);
  const long double t = static_cast<long double>(steps) * static_cast<long double>(p.dt);
  const long double expected = theta0 + static_cast<long double>(w) * t;
  return std::fabs(z_angle<T>(sim.q_OB()) - expected);
}

}  // namespace

TEST_GROUP(CompensatedSum){};

TEST(CompensatedSum, IncrementsBelowHalfAnUlpAddUpToTheirSum) {
  // 1 + 10^5 · 2^-26: each increment is a quarter of an ulp of 1 in float, so 1.0f + dx == 1.0f.
  const float dx = std::ldexp(1.0f, -26);
  CHECK(1.0f + dx == 1.0f);
  Eigen::Matrix<float, 2, 1> x(1.0f, -1.0f), e(0.0f, 0.0f), d(dx, -dx);
  for (int i = 0; i < 100000; ++i) attsim::compensated_add(x, e, d);
  const long double exact = 1.0L + 100000.0L * std::ldexp(1.0L, -26);  // 1.00149011611938...
  // x + e carries the sum to the rounding of the increments' sum itself; x alone to half an ulp.
  DOUBLES_EQUAL(static_cast<double>(exact), static_cast<double>(x(0)), 6e-8 * 1.0015);
  DOUBLES_EQUAL(static_cast<double>(-exact), static_cast<double>(x(1)), 6e-8 * 1.0015);
  DOUBLES_EQUAL(0.0, static_cast<double>(static_cast<long double>(x(0)) + static_cast<long double>(e(0)) - exact), 1e-12);
}

TEST(CompensatedSum, AFloatSimulatorKeepsARotationThatPlainSummationLosesEntirely) {
  // w = 4e-7 rad/s: the quaternion's increments, ½ · 0.707 · w · dt ≈ 1.4e-8 per step, are below half
  // an ulp of 0.707 (3.0e-8) in float. Over 10^5 steps (10^4 s) the body turns 4e-3 rad.
  bool lost = false;
  const long double err = slow_spin_error<float>(4e-7f, 100000, lost);
  CHECK(lost);                  // plain summation: the state never moves, an error of 4e-3 rad
  CHECK(err < 1e-6L);           // compensated: the float quaternion's own resolution (~1e-7 rad)
}

TEST(CompensatedSum, ADoubleSimulatorKeepsARotationThatPlainSummationLosesEntirely) {
  // The same in double: increments ½ · 0.707 · w · dt ≈ 3.5e-17 below half an ulp of 0.707 (5.6e-17);
  // the body turns 1e-11 rad over 10^5 steps.
  bool lost = false;
  const long double err = slow_spin_error<double>(1e-15, 100000, lost);
  CHECK(lost);
  CHECK(err < 1e-14L);
}

TEST(CompensatedSum, RenormalisationKeepsTheStoredNormWithinItsBoundAndTheReadOutUnit) {
  // A fast spin (|ω| dt = 1.2): RK4 shrinks |q| by ~1e-4 per step, so the bound is crossed every few
  // steps and the renormalisation runs through the compensated sum.
  attsim::SimulatorParams<float> p;
  p.gravity_gradient.enabled = false;
  p.omega_BN_B = attsim::Vec3<float>(3.0f, -4.0f, 11.0f);
  attsim::Simulator<float> sim;
  CHECK(sim.init(p) == attsim::Status::ok);
  for (int i = 0; i < 2000; ++i) {
    CHECK(sim.step(1) == attsim::Status::ok);
    const float n2 = sim.state().head<4>().squaredNorm();
    CHECK(std::fabs(n2 - 1.0f) <= attsim::Simulator<float>::renormalise_above);
    DOUBLES_EQUAL(1.0, static_cast<double>(sim.q_OB().norm()), 2e-7);
  }
}

TEST(CompensatedSum, ARenormalisationFarFromUnitNormKeepsTheAttitudeOfTheRk4Step) {
  // A spin about z at 50 rad/s with dt = 0.1 s: RK4 multiplies (q_w, q_z), as the complex number
  // q_w + i q_z, by R(iφ) = 1 + iφ − φ²/2 − iφ³/6 + φ⁴/24 with φ = w dt / 2 = 2.5, so |q| halves at every
  // step (|R| = 0.51) and each step renormalises far from unit norm. The attitude after n steps is the
  // rotation about z by 2 n arg R(iφ), the method's own closed form.
  const float w = 50.0f;
  attsim::SimulatorParams<float> p = slow_spin<float>(w, 0.0L);
  attsim::Simulator<float> sim;
  CHECK(sim.init(p) == attsim::Status::ok);
  const long double phi = static_cast<long double>(w) * static_cast<long double>(p.dt) / 2;
  const long double half_angle = std::atan2(phi - phi * phi * phi / 6, 1 - phi * phi / 2 + phi * phi * phi * phi / 24);
  for (int n = 1; n <= 20; ++n) {
    CHECK(sim.step(1) == attsim::Status::ok);
    const long double expected = std::remainder(2 * n * half_angle, 2 * 3.14159265358979323846L);
    const long double got = std::remainder(z_angle<float>(sim.q_OB()), 2 * 3.14159265358979323846L);
    DOUBLES_EQUAL(static_cast<double>(expected), static_cast<double>(got), 1e-5);
  }
}
