// finder_test.cpp — the equilibrium finder: the gravity-gradient closed form (24 equilibria, 4 minima),
// fixed points of the firmware's own derivative, degenerate families, completeness.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "attsim/equilibria/finder.hpp"
#include "attsim/equilibria/so3.hpp"
#include "bodies.hpp"
#include "default_satellite.hpp"
#include "firmware_check.hpp"
#include "support/random_attitude.hpp"

#include "CppUTest/TestHarness.h"

using attsim::equilibria::EquilibriumSet;
using attsim::equilibria::find_equilibria;
using attsim::equilibria::FinderOptions;
using Eigen::Matrix3d;

namespace {

// Every found equilibrium is a fixed point of attsim::Simulator<double>::dynamics().
void check_firmware_fixed_points(const attsim::SimulatorParams<double>& p, const EquilibriumSet& s) {
  const double scale = s.potential.scale;
  for (const auto& e : s.equilibria) {
    const attsim::test::FirmwareResidual r = attsim::test::firmware_residual(p, e.C_OB);
    CHECK(r.init_ok);
    CHECK(r.relative_rate <= 1e-15 * p.orbit.rate());
    CHECK(r.q_dot <= 1e-15 * p.orbit.rate());
    CHECK(r.net_torque <= 1e-12 * scale);
    CHECK(e.residual_torque <= 1e-12 * scale);
  }
}

// Σ over equilibria of (−1)^index: the Euler characteristic of SO(3), 0 — independent of the finder's check.
int alternating_sum(const EquilibriumSet& s) {
  int sum = 0;
  for (const auto& e : s.equilibria) sum += (e.morse_index % 2 == 0) ? 1 : -1;
  return sum;
}

}  // namespace

TEST_GROUP(Finder){};

TEST(Finder, GravityGradientOnATriaxialBodyHas24EquilibriaOf4AreEnergyMinima) {
  // A > B > C and the other orders: the closed form is the same (each orbital axis along a principal axis).
  const double moments[][3] = {{0.03, 0.025, 0.006}, {0.006, 0.03, 0.025}, {0.02, 0.011, 0.028}};
  for (const auto& J : moments) {
    const attsim::SimulatorParams<double> p = attsim::test::gravity_gradient_body(J[0], J[1], J[2]);
    const EquilibriumSet s = find_equilibria(p);
    LONGS_EQUAL(24, s.equilibria.size());
    CHECK(s.degenerate.empty());
    CHECK(s.morse_check_passed);
    LONGS_EQUAL(0, alternating_sum(s));
    const int i_max = static_cast<int>(std::max_element(J, J + 3) - J);
    const int i_min = static_cast<int>(std::min_element(J, J + 3) - J);
    int minima = 0;
    std::vector<Matrix3d> seen;
    for (const auto& e : s.equilibria) {
      // A signed permutation matrix with det +1: |entries| are 0 or 1, one 1 per row.
      for (int i = 0; i < 3; ++i) {
        int ones = 0;
        for (int j = 0; j < 3; ++j) {
          const double a = std::fabs(e.C_OB(i, j));
          CHECK(a < 1e-12 || std::fabs(a - 1.0) < 1e-12);
          ones += a > 0.5;
        }
        LONGS_EQUAL(1, ones);
      }
      DOUBLES_EQUAL(1.0, e.C_OB.determinant(), 1e-12);
      for (const Matrix3d& c : seen) CHECK(attsim::equilibria::rotation_distance(c, e.C_OB) > 0.1);
      seen.push_back(e.C_OB);
      // Energy minimum exactly when the largest moment is about the orbit normal Y and the smallest
      // about the radial Z (V = (3/2)ω0² J_Z − ½ ω0² J_Y).
      const bool expected_min = std::fabs(std::fabs(e.C_OB(1, i_max)) - 1.0) < 1e-12 &&
                                std::fabs(std::fabs(e.C_OB(2, i_min)) - 1.0) < 1e-12;
      CHECK_EQUAL(expected_min, e.energy_minimum);
      minima += e.energy_minimum;
    }
    LONGS_EQUAL(4, minima);
    check_firmware_fixed_points(p, s);
  }
}

TEST(Finder, EveryEquilibriumIsAFixedPointOfTheFirmwareDerivative) {
  // The default satellite (magnet, shell, gravity gradient, drag), an inclined orbit with drag and
  // random triaxial bodies with every torque on.
  std::vector<attsim::SimulatorParams<double>> cases;
  cases.push_back(attsim::host::default_satellite<double>());
  attsim::SimulatorParams<double> inclined = attsim::test::gravity_gradient_body(0.031, 0.022, 0.012);
  inclined.orbit.inclination = 97.4 * M_PI / 180.0;
  inclined.aero.enabled = true;
  inclined.aero.force = 2e-6;
  inclined.aero.r_cp_B = attsim::Vec3<double>(0.01, 0.02, -0.005);
  cases.push_back(inclined);
  attsim::test::Random rng(21);
  for (int k = 0; k < 6; ++k) {
    attsim::SimulatorParams<double> p = attsim::host::default_satellite<double>();
    p.inertia = attsim::Vec3<double>(rng.uniform(0.02, 0.03), rng.uniform(0.015, 0.025), rng.uniform(0.01, 0.015));
    p.magnet.m_B = rng.vector(2e-3);
    attsim::make_shell<double>(rng.uniform(1.0, 20.0), rng.vector(1.0), p.shell);
    p.aero.r_cp_B = rng.vector(0.03);
    cases.push_back(p);
  }
  for (const auto& p : cases) {
    const EquilibriumSet s = find_equilibria(p);
    CHECK(s.equilibria.size() >= 4);  // Morse: at least one of each index 0..3
    CHECK(s.morse_check_passed);
    check_firmware_fixed_points(p, s);
  }
}

TEST(Finder, GravityGradientWithDragHasBetween8And24EquilibriaAndMoreStartsFindNoMore) {
  attsim::test::Random rng(22);
  for (int k = 0; k < 12; ++k) {
    attsim::SimulatorParams<double> p = attsim::test::gravity_gradient_body(rng.uniform(0.02, 0.04), rng.uniform(0.02, 0.04),
                                                              rng.uniform(0.015, 0.03));
    p.aero.enabled = true;
    p.aero.force = 1e-6;
    p.aero.r_cp_B = rng.vector(0.04);
    const EquilibriumSet s = find_equilibria(p);
    CHECK(s.equilibria.size() >= 8 && s.equilibria.size() <= 24);
    CHECK(s.morse_check_passed);
    FinderOptions many;
    many.starts = 8192;
    const EquilibriumSet t = find_equilibria(p, many);
    LONGS_EQUAL(t.equilibria.size(), s.equilibria.size());
    for (const auto& e : t.equilibria) {
      bool found = false;
      for (const auto& f : s.equilibria) found = found || attsim::equilibria::rotation_distance(e.C_OB, f.C_OB) < 1e-8;
      CHECK(found);
    }
  }
}

TEST(Finder, AxisymmetricBodyUnderGravityGradientHasSixCirclesOfEquilibriaReportedAsDegenerate) {
  // B = C: V is invariant under rotation about body x, so every critical point lies on a circle: the
  // symmetry axis along ±X, ±Y or ±Z. None is counted.
  const attsim::SimulatorParams<double> p = attsim::test::gravity_gradient_body(0.02, 0.03, 0.03);
  const EquilibriumSet s = find_equilibria(p);
  LONGS_EQUAL(0, s.equilibria.size());
  LONGS_EQUAL(6, s.degenerate.size());
  CHECK_FALSE(s.morse_check_passed);
  std::vector<Eigen::Vector3d> axes;
  for (const auto& d : s.degenerate) {
    LONGS_EQUAL(1, d.dimension);
    CHECK(d.closed_curve);
    const Eigen::Vector3d x_O = d.C_OB.col(0);  // the symmetry axis in orbital axes
    CHECK(std::fabs(x_O.cwiseAbs().maxCoeff() - 1.0) < 1e-9);
    for (const auto& a : axes) CHECK((a - x_O).norm() > 0.5);
    axes.push_back(x_O);
  }
}

TEST(Finder, SphericalBodyWithoutOtherTorquesIsOneThreeDimensionalFamily) {
  const EquilibriumSet s = find_equilibria(attsim::test::gravity_gradient_body(0.02, 0.02, 0.02));
  LONGS_EQUAL(0, s.equilibria.size());
  LONGS_EQUAL(1, s.degenerate.size());
  LONGS_EQUAL(3, s.degenerate[0].dimension);
}

TEST(Finder, StartCountAndToleranceAreHonoured) {
  attsim::SimulatorParams<double> p = attsim::test::gravity_gradient_body(0.03, 0.025, 0.006);
  p.aero.enabled = true;
  p.aero.force = 1e-6;
  p.aero.r_cp_B = attsim::Vec3<double>(0.01, -0.02, 0.015);
  FinderOptions o;
  o.starts = 64;
  o.max_starts = 64;  // no doubling
  o.gradient_tolerance = 1e-10;
  const EquilibriumSet s = find_equilibria(p, o);
  LONGS_EQUAL(64, s.starts);
  CHECK(s.converged > 0 && s.converged <= s.starts);
  CHECK(!s.equilibria.empty());
  for (const auto& e : s.equilibria) CHECK(e.residual_torque <= o.gradient_tolerance * s.potential.scale);
  // A tolerance below the gradient's round-off (about 1e-16 of the scale) is never met: no start converges.
  o.gradient_tolerance = 1e-30;
  const EquilibriumSet t = find_equilibria(p, o);
  LONGS_EQUAL(64, t.starts);
  LONGS_EQUAL(0, t.converged);
  LONGS_EQUAL(0, t.equilibria.size());
}
