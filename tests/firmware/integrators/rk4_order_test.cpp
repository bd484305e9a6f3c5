// rk4_order_test.cpp — fourth order: on the torque-free axisymmetric body (closed form) the error after a
// fixed time falls 16× per halving of dt, and the error of a single step 32× (local error of order dt^5).
#include <cmath>
#include <string>

#include "attsim/math/quaternion.hpp"
#include "attsim/sim/simulator.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Mat3;
using attsim::Vec3;

namespace {
// Closed form of the torque-free symmetric top (A = B): with H the angular momentum, the body turns
// about ĥ at φ̇ = |H|/A and about its own z at ψ̇ = r (A − C)/A:  C_NB(t) = R_ĥ(φ̇ t) C_NB(0) R_z(ψ̇ t).
struct SymmetricTop {
  double A, C;
  Vec3<double> w0;  // initial body rate [rad/s]

  Mat3<double> attitude(double t) const {
    const Vec3<double> H_B(A * w0(0), A * w0(1), C * w0(2));  // C_NB(0) = I, so H_N = H_B(0)
    const double phidot = H_B.norm() / A, psidot = w0(2) * (A - C) / A;
    return (Eigen::AngleAxis<double>(phidot * t, H_B.normalized()) *
            Eigen::AngleAxis<double>(psidot * t, Eigen::Vector3d::UnitZ())).toRotationMatrix();
  }
};

// Attitude error [rad] of a run of `steps` steps of dt against the closed form.
double error_after(const SymmetricTop& top, double dt, int steps) {
  attsim::SimulatorParams<double> p;
  p.inertia = Vec3<double>(top.A, top.A, top.C);
  p.gravity_gradient.enabled = false;
  p.orbit.mu = 1e-30;  // a non-rotating orbital frame (ω0 ~ 1e-25 rad/s): O is inertial here
  p.omega_BN_B = top.w0;
  p.dt = dt;
  attsim::Simulator<double> sim;
  CHECK(sim.init(p) == attsim::Status::ok);
  CHECK(sim.step(static_cast<std::uint32_t>(steps)) == attsim::Status::ok);
  const Mat3<double> exact = top.attitude(dt * steps);
  return Eigen::AngleAxis<double>(exact.transpose() * sim.C_OB()).angle();
}
}  // namespace

TEST_GROUP(Rk4Order){};

TEST(Rk4Order, ErrorFallsSixteenfoldPerHalvingOfTheStep) {
  const SymmetricTop top{0.03, 0.006, Vec3<double>(0.2, -0.1, 0.5)};
  const double T = 40.0;
  // From |ω| dt ≈ 0.07 down, the leading error term dominates (ratios 17.2, 16.6, 16.3, 16.2).
  double dt = 0.125, previous = 0.0;
  for (int k = 0; k <= 4; ++k, dt /= 2) {
    const double e = error_after(top, dt, static_cast<int>(std::lround(T / dt)));
    CHECK(e > 1e-12);  // still far above round-off
    if (k > 0) {
      const double ratio = previous / e;
      if (ratio < 16.0 * 0.9 || ratio > 16.0 * 1.1) FAIL(("ratio " + std::to_string(ratio)).c_str());
    }
    previous = e;
  }
}

TEST(Rk4Order, OneStepErrorFallsAsTheStepToThePowerOrderPlusOne) {
  // A single step's error is of order dt^(p+1) with p = 4, the classical Runge–Kutta order. Measured
  // ratios 31.87, 31.97, 31.99 for dt = 0.5 → 0.0625 s (|ω| dt from 0.27 to 0.034).
  const SymmetricTop top{0.03, 0.006, Vec3<double>(0.2, -0.1, 0.5)};
  const double expected = std::pow(2.0, 4 + 1);
  double dt = 0.5, previous = 0.0;
  for (int k = 0; k <= 3; ++k, dt /= 2) {
    const double e = error_after(top, dt, 1);
    CHECK(e > 1e-12);  // still far above round-off
    if (k > 0) {
      const double ratio = previous / e;
      if (ratio < expected * 0.9 || ratio > expected * 1.1) FAIL(("ratio " + std::to_string(ratio)).c_str());
    }
    previous = e;
  }
}
