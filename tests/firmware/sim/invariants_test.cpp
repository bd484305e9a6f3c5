// invariants_test.cpp — first integrals of docs/model.md §5 over 10 orbits at dt = 1 s, double.
#include <cmath>

#include "attsim/math/angles.hpp"
#include "attsim/sim/simulator.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Mat3;
using attsim::Status;
using attsim::Vec3;

namespace {
const double kDeg = M_PI / 180.0;

attsim::SimulatorParams<double> base() {
  attsim::SimulatorParams<double> p;
  p.inertia = Vec3<double>(0.03, 0.025, 0.006);
  p.orbit.radius = 6378137.0 + 500e3;
  p.q_OB = attsim::quaternion_from_dcm<double>(attsim::dcm_from_angles<double>(Vec3<double>(10 * kDeg, 5 * kDeg, -3 * kDeg)));
  p.dt = 1.0;
  return p;
}

// Steps of dt = 1 s in ten orbits of the 500 km orbit.
std::uint32_t ten_orbits(const attsim::SimulatorParams<double>& p) {
  return static_cast<std::uint32_t>(std::lround(10.0 * 2.0 * M_PI / p.orbit.rate() / p.dt));
}

// Orbital axes in N on the prograde equatorial orbit at argument of latitude u: C_NO = [X Y Z].
Mat3<double> C_NO(double u) {
  Mat3<double> c;
  c << -std::sin(u), 0, std::cos(u), std::cos(u), 0, std::sin(u), 0, 1, 0;
  return c;
}
}  // namespace

TEST_GROUP(Invariants){};

TEST(Invariants, TorqueFreeBodyKeepsItsEnergyAndInertialAngularMomentum) {
  attsim::SimulatorParams<double> p = base();
  p.gravity_gradient.enabled = false;
  p.omega_BN_B = Vec3<double>(0.004, -0.003, 0.01);
  attsim::Simulator<double> sim;
  CHECK(sim.init(p) == Status::ok);
  auto energy = [&] { return 0.5 * sim.omega_BN_B().dot(p.inertia.cwiseProduct(sim.omega_BN_B())); };
  auto momentum = [&] {
    const double u = p.orbit.arg_latitude(p.orbit.rate(), sim.time());
    return Vec3<double>(C_NO(u) * sim.C_OB() * p.inertia.cwiseProduct(sim.omega_BN_B()));
  };
  const double T0 = energy();
  const Vec3<double> H0 = momentum();
  CHECK(sim.step(ten_orbits(p)) == Status::ok);
  DOUBLES_EQUAL(0.0, (energy() - T0) / T0, 1e-10);
  // The direction of H_N is carried by the attitude, whose RK4 truncation error grows linearly in time:
  // 2.2e-9 here, 16× less at dt = 0.5 s (so it is truncation, not a modelling error); 1e-8 bounds it.
  DOUBLES_EQUAL(0.0, (momentum() - H0).norm() / H0.norm(), 1e-8);
}

TEST(Invariants, JacobiIntegralWithAllTorquesDriftsLessThanOneInTenToTheTen) {
  attsim::SimulatorParams<double> p = base();
  p.magnet.enabled = true;
  p.magnet.m_B = Vec3<double>(0.0, 0.002, 0.01);
  attsim::make_shell<double>(200.0, Vec3<double>(0, 0.3, 1), p.shell);
  p.aero.enabled = true;
  p.aero.force = 1e-6;
  p.aero.r_cp_B = Vec3<double>(0.02, 0.005, -0.01);
  p.omega_BN_B = Vec3<double>(2e-4, 1.0e-3, -3e-4);
  attsim::Simulator<double> sim;
  CHECK(sim.init(p) == Status::ok);
  double e0 = 0.0, e1 = 0.0;
  CHECK(sim.energy(e0) == Status::ok);
  CHECK(sim.step(ten_orbits(p)) == Status::ok);
  CHECK(sim.energy(e1) == Status::ok);
  DOUBLES_EQUAL(0.0, (e1 - e0) / std::fabs(e0), 1e-10);
}

TEST(Invariants, MagneticTorqueAloneInAFixedFieldKeepsEnergyAndMomentumAlongTheField) {
  attsim::SimulatorParams<double> p = base();
  p.gravity_gradient.enabled = false;
  p.magnet.enabled = true;
  p.magnet.m_B = Vec3<double>(0.003, 0.0, 0.01);
  attsim::make_shell<double>(300.0, Vec3<double>(0, 0, 1), p.shell);
  p.omega_BN_B = Vec3<double>(1e-3, -2e-3, 4e-3);
  attsim::Simulator<double> sim;
  CHECK(sim.init(p) == Status::ok);
  const double B0 = attsim::DipoleField<double>(p.field, p.orbit.radius, 0.0).magnitude_scale();
  auto B_B = [&] { return Vec3<double>(sim.C_OB().transpose() * Vec3<double>(0, B0, 0)); };
  auto energy = [&] {
    const Vec3<double> w = sim.omega_BN_B(), B = B_B();
    return 0.5 * w.dot(p.inertia.cwiseProduct(w)) - p.magnet.m_B.dot(B) - 0.5 * B.dot(p.shell.K * B);
  };
  auto h_along_field = [&] { return p.inertia.cwiseProduct(sim.omega_BN_B()).dot(B_B() / B0); };
  const double E0 = energy(), h0 = h_along_field();
  CHECK(sim.step(ten_orbits(p)) == Status::ok);
  // RK4 truncation at dt = 1 s dominates: 1.6e-10 and 6.9e-11 on x86-64, about 160× less at dt = 0.5 s.
  // The tumbling path, hence the sum of truncation errors, depends on rounding (fused multiply-adds on
  // Arm give another path), so the bound leaves a factor 6; a wrong torque breaks it by orders.
  DOUBLES_EQUAL(0.0, (energy() - E0) / std::fabs(E0), 1e-9);
  DOUBLES_EQUAL(0.0, (h_along_field() - h0) / std::fabs(h0), 1e-9);
}

TEST(Invariants, AnAxisymmetricBodyFreeOfTorqueKeepsItsAxialRateExactlyInFloat) {
  // A = B: Euler's C ω̇_z = (A − B) ω_x ω_y + M_z is exactly zero without torque, so ω_z is constant
  // while ω_x, ω_y precess about the axis (a closed form). In float every step must leave ω_z bit for
  // bit as it was: a gyroscopic term formed from two rounded products (ω_x B ω_y − ω_y A ω_x) would not.
  attsim::SimulatorParams<float> p;
  p.gravity_gradient.enabled = false;
  p.inertia = Vec3<float>(0.03f, 0.03f, 0.006f);
  // A slow axial rate (its ulp 1e-10 rad/s) under a fast transverse one: rounding noise in the axial
  // equation would move it within a few steps. The transverse rate turns at (C − A)/A ω_z = −1.6e-3 rad/s.
  p.omega_BN_B = Vec3<float>(0.06f, -0.08f, 0.002f);
  p.dt = 1.0f;
  attsim::Simulator<float> sim;
  CHECK(sim.init(p) == Status::ok);
  const float w_z = sim.omega_BN_B()(2);
  double transverse_max = 0, transverse_min = 1, w_x_min = 1, w_x_max = -1;
  for (int i = 0; i < 20000; ++i) {
    CHECK(sim.step(1) == Status::ok);
    CHECK(sim.omega_BN_B()(2) == w_z);
    const double w_x = static_cast<double>(sim.omega_BN_B()(0));
    const double t = std::hypot(w_x, static_cast<double>(sim.omega_BN_B()(1)));
    transverse_max = std::fmax(transverse_max, t);
    transverse_min = std::fmin(transverse_min, t);
    w_x_min = std::fmin(w_x_min, w_x);
    w_x_max = std::fmax(w_x_max, w_x);
  }
  // Premise: the transverse rate turns about the axis (ω_x takes both signs) at its constant magnitude.
  CHECK(w_x_min < -0.09 && w_x_max > 0.09);
  DOUBLES_EQUAL(0.1, transverse_max, 1e-6);
  DOUBLES_EQUAL(0.1, transverse_min, 1e-6);
}
