// potential_test.cpp — V(C_OB) of potential.hpp against the firmware: its Jacobi integral at rest in the
// orbital frame and its net torque, at random attitudes; derivatives against finite differences.
#include <cmath>
#include <string>

#include <Eigen/Core>

#include "attsim/equilibria/error.hpp"
#include "attsim/equilibria/potential.hpp"
#include "attsim/equilibria/so3.hpp"
#include "attsim/math/quaternion.hpp"
#include "attsim/sim/simulator.hpp"
#include "default_satellite.hpp"
#include "firmware_check.hpp"
#include "support/random_attitude.hpp"

#include "CppUTest/TestHarness.h"

using attsim::equilibria::make_potential;
using attsim::equilibria::OrbitalPotential;
using attsim::equilibria::rotation_exp;
using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

// A satellite with every torque on, an asymmetric body and a tilted magnet, shell and centre of pressure.
attsim::SimulatorParams<double> everything_on() {
  attsim::SimulatorParams<double> p = attsim::host::default_satellite<double>();
  p.inertia = attsim::Vec3<double>(0.031, 0.027, 0.0065);
  p.magnet.m_B = attsim::Vec3<double>(0.01, -0.02, 0.03);
  attsim::make_shell<double>(150.0, attsim::Vec3<double>(0.3, 0.2, 1.0), p.shell);
  p.aero.r_cp_B = attsim::Vec3<double>(0.02, -0.01, 0.015);
  return p;
}

Matrix3d random_attitude(attsim::test::Random& rng) {
  return attsim::dcm_from_quaternion<double>(rng.unit_quaternion());
}

// p with the attitude C_OB = C and at rest in the orbital frame (omega_BN_B = ω0 Ŷ_B).
attsim::SimulatorParams<double> at_rest_in_orbit_frame(const attsim::SimulatorParams<double>& p, const Matrix3d& C) {
  attsim::SimulatorParams<double> q = p;
  const attsim::Mat3<double> Cf = C;
  q.q_OB = attsim::quaternion_from_dcm<double>(Cf);
  q.omega_BN_B = p.orbit.rate() * Cf.row(1).transpose();
  return q;
}

}  // namespace

TEST_GROUP(Potential){};

TEST(Potential, EqualsTheFirmwareJacobiIntegralAtRestInTheOrbitalFrame) {
  const attsim::SimulatorParams<double> p = everything_on();
  const OrbitalPotential V = make_potential(p);
  attsim::test::Random rng(11);
  for (int k = 0; k < 300; ++k) {
    const Matrix3d C = random_attitude(rng);
    attsim::Simulator<double> sim;
    CHECK(sim.init(at_rest_in_orbit_frame(p, C)) == attsim::Status::ok);
    double E = 0.0;
    CHECK(sim.energy(E) == attsim::Status::ok);
    DOUBLES_EQUAL(0.0, (V.value(C) - E) / V.scale, 1e-12);
  }
}

TEST(Potential, GradientIsMinusTheFirmwareNetTorqueAtRest) {
  const attsim::SimulatorParams<double> p = everything_on();
  const OrbitalPotential V = make_potential(p);
  attsim::test::Random rng(12);
  for (int k = 0; k < 300; ++k) {
    const Matrix3d C = random_attitude(rng);
    attsim::Simulator<double> sim;
    CHECK(sim.init(at_rest_in_orbit_frame(p, C)) == attsim::Status::ok);
    attsim::StateVector<double> dx;
    sim.dynamics()(sim.state(), dx, 0.0);
    const Vector3d net = p.inertia.cwiseProduct(attsim::Vec3<double>(dx.tail<3>()));  // J dω/dt
    DOUBLES_EQUAL(0.0, (V.gradient(C) + net).norm() / V.scale, 1e-12);
  }
}

TEST(Potential, DerivativesMatchFiniteDifferencesOfTheValue) {
  const OrbitalPotential V = make_potential(everything_on());
  attsim::test::Random rng(13);
  const double h = 1e-4;
  auto at = [&](const Matrix3d& C, const Vector3d& phi) { return V.value(C * rotation_exp(phi)); };
  for (int k = 0; k < 50; ++k) {
    const Matrix3d C = random_attitude(rng);
    Vector3d g;
    Matrix3d H;
    V.derivatives(C, g, H);
    CHECK((g - V.gradient(C)).norm() <= 1e-15 * V.scale);
    for (int i = 0; i < 3; ++i) {
      const Vector3d ei = h * Vector3d::Unit(i);
      DOUBLES_EQUAL(g(i) / V.scale, (at(C, ei) - at(C, -ei)) / (2 * h) / V.scale, 1e-8);
      for (int j = 0; j < 3; ++j) {
        const Vector3d ej = h * Vector3d::Unit(j);
        const double fd = (at(C, ei + ej) - at(C, ei - ej) - at(C, -ei + ej) + at(C, -ei - ej)) / (4 * h * h);
        DOUBLES_EQUAL(H(i, j) / V.scale, fd / V.scale, 1e-6);
      }
    }
  }
}

TEST(Potential, RetrogradeEquatorialOrbitKeepsTheMagneticTerms) {
  attsim::SimulatorParams<double> p = everything_on();
  p.orbit.inclination = M_PI;
  const OrbitalPotential V = make_potential(p);
  attsim::test::Random rng(14);
  for (int k = 0; k < 20; ++k) {
    const Matrix3d C = random_attitude(rng);
    const attsim::test::FirmwareResidual r = attsim::test::firmware_residual(p, C);
    CHECK(r.init_ok);
    DOUBLES_EQUAL(V.gradient(C).norm() / V.scale, r.net_torque / V.scale, 1e-12);
  }
}

TEST(Potential, MagneticTorqueOnAnInclinedOrbitIsRejectedNamingTheInclination) {
  attsim::SimulatorParams<double> p = everything_on();
  p.orbit.inclination = 51.6 * M_PI / 180.0;
  try {
    make_potential(p);
    FAIL("an inclined orbit with a magnet was accepted");
  } catch (const attsim::equilibria::EquilibriaError& e) {
    CHECK(std::string(e.what()).find("orbit.inclination") != std::string::npos);
  }
  p.magnet.enabled = false;
  p.shell.enabled = false;
  make_potential(p);  // gravity gradient and drag: any inclination
}

TEST(Potential, InvalidParametersAreRejectedNamingTheProblem) {
  attsim::SimulatorParams<double> p = everything_on();
  p.inertia(1) = -0.01;
  try {
    make_potential(p);
    FAIL("a negative moment of inertia was accepted");
  } catch (const attsim::equilibria::EquilibriaError& e) {
    CHECK(std::string(e.what()).find("non_positive_inertia") != std::string::npos);
  }
}
