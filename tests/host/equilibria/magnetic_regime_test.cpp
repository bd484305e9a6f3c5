// magnetic_regime_test.cpp — paper 1 (Khentov), equatorial orbit, gravity gradient with a permanent moment
// I and a soft shell along y3 (docs/model.md §6, §8). Regime: y1 along the radius vector Z, y3 along the orbit
// normal Y (I ∥ H), y2 along the velocity X. Its second variation (re-derived, docs/model.md §8) is diagonal:
//   about y1: IH + ζ + ω0²(A3 − A2),   about y2: IH + ζ + 4ω0²(A3 − A1),   about y3: 3ω0²(A2 − A1),
// with H = |B| and ζ = k H². So with A2 > A1 and A3 ≥ A1 the equilibrium is an energy minimum exactly when
// IH + ζ + ω0²(A3 − A2) > 0, the condition that replaces A3 > A2 of the non-magnetic case.
#include <cmath>

#include <Eigen/Core>

#include "attsim/equilibria/finder.hpp"
#include "attsim/equilibria/so3.hpp"
#include "firmware_check.hpp"

#include "CppUTest/TestHarness.h"

using attsim::equilibria::find_equilibria;
using attsim::equilibria::LinearStability;
using Eigen::Matrix3d;

namespace {

struct Khentov {
  attsim::SimulatorParams<double> p;
  double w2 = 0.0;  //!< [1/s²] ω0²
  double H = 0.0;   //!< [T] field magnitude on the orbit
};

// A1, A2, A3 about y1, y2, y3 = body x, y, z; moment I [A m²] and shell k [A m²/T] along y3.
Khentov khentov(double A1, double A2, double A3, double I, double k) {
  Khentov s;
  s.p.inertia = attsim::Vec3<double>(A1, A2, A3);
  s.p.orbit.radius = 6378137.0 + 500e3;
  s.p.magnet.enabled = I != 0.0;
  s.p.magnet.m_B = attsim::Vec3<double>(0, 0, I);
  if (k != 0.0) attsim::make_shell<double>(k, attsim::Vec3<double>(0, 0, 1), s.p.shell);
  s.w2 = s.p.orbit.rate() * s.p.orbit.rate();
  const double R = s.p.orbit.radius, Rr = s.p.field.reference_radius;
  s.H = s.p.field.equatorial * std::pow(Rr / R, 3);  // docs/model.md §4, i = 0
  return s;
}

// The regime's attitude: rows X̂_B = y2, Ŷ_B = y3, Ẑ_B = y1.
Matrix3d regime() {
  Matrix3d C;
  C << 0, 1, 0, 0, 0, 1, 1, 0, 0;
  return C;
}

}  // namespace

TEST_GROUP(Paper1){};

TEST(Paper1, RadialY1NormalY3IsAnEnergyMinimumExactlyWhenIHPlusZetaPlusOmega2A3MinusA2IsPositive) {
  // A2 > A3: unstable without magnetism (A3 > A2 fails); the magnet and the shell can stiffen it.
  const double A1 = 0.012, A2 = 0.03, A3 = 0.02;
  const Khentov base = khentov(A1, A2, A3, 0, 0);
  const double threshold = base.w2 * (A2 - A3);  // IH + ζ must exceed this [J]
  int stable = 0, unstable = 0;
  for (double f : {-1.0, 0.3, 0.8, 0.95, 1.05, 1.2, 2.0, 10.0}) {
    for (double shell_share : {0.0, 0.5, 1.0}) {
      // Split IH + ζ = f · threshold between the magnet and the shell (ζ ≥ 0: k ≥ 0).
      const double total = f * threshold;
      const double zeta = total > 0 ? shell_share * total : 0.0;
      const double I = (total - zeta) / base.H;
      const Khentov s = khentov(A1, A2, A3, I, zeta / (base.H * base.H));
      const double condition = I * s.H + zeta + s.w2 * (A3 - A2);
      const double other = I * s.H + zeta + 4 * s.w2 * (A3 - A1);
      const auto set = find_equilibria(s.p);
      int found = 0;
      for (const auto& e : set.equilibria) {
        if (attsim::equilibria::rotation_distance(e.C_OB, regime()) > 1e-9) continue;
        ++found;
        const bool expected = condition > 0 && other > 0;  // A2 > A1 holds here
        CHECK_EQUAL(expected, e.energy_minimum);
        // Where it fails only about y1 the index is 1: no gyroscopic rescue, linearly unstable.
        if (expected) {
          CHECK(e.linear.stability == LinearStability::stable);
          ++stable;
        } else if (other > 0) {
          LONGS_EQUAL(1, e.morse_index);
          CHECK(e.linear.stability == LinearStability::unstable);
          ++unstable;
        }
        // The stiffness about y1 is the condition itself: the Hessian's eigenvalue along body x.
        Eigen::Vector3d g;
        Matrix3d Hs;
        set.potential.derivatives(e.C_OB, g, Hs);
        DOUBLES_EQUAL(condition / threshold, Hs(0, 0) / threshold, 1e-9);
        DOUBLES_EQUAL(other / threshold, Hs(1, 1) / threshold, 1e-9);
        DOUBLES_EQUAL(3 * s.w2 * (A2 - A1) / threshold, Hs(2, 2) / threshold, 1e-9);
      }
      LONGS_EQUAL(1, found);
    }
  }
  CHECK(stable > 5);
  CHECK(unstable > 5);
}

TEST(Paper1, WithoutMagnetismTheRegimeIsStableIffA3GreaterA2GreaterA1) {
  const double orders[][3] = {{0.01, 0.02, 0.025}, {0.01, 0.025, 0.02}, {0.02, 0.01, 0.025}};
  const bool expected[] = {true, false, false};
  for (int k = 0; k < 3; ++k) {
    const Khentov s = khentov(orders[k][0], orders[k][1], orders[k][2], 0, 0);
    bool seen = false;
    for (const auto& e : find_equilibria(s.p).equilibria) {
      if (attsim::equilibria::rotation_distance(e.C_OB, regime()) > 1e-9) continue;
      seen = true;
      CHECK_EQUAL(expected[k], e.energy_minimum);
    }
    CHECK(seen);
  }
}

TEST(Paper1, TiltedRegimeY1AlongTheVelocityHasCosNuFromThePaper) {
  // y1 normal to the plane z2 z3 (along ±X), y3 in that plane at angle ν from H:
  // cos ν = −IH / [4 ω0² (A3 − A2) + ζ].
  const double A1 = 0.015, A2 = 0.03, A3 = 0.02;
  const Khentov base = khentov(A1, A2, A3, 0, 0);
  for (double c : {-0.6, 0.2, 0.75}) {
    const double zeta = 0.5 * base.w2 * (A2 - A3);
    const double I = -c * (4 * base.w2 * (A3 - A2) + zeta) / base.H;
    const Khentov s = khentov(A1, A2, A3, I, zeta / (base.H * base.H));
    const double cos_nu = -I * s.H / (4 * s.w2 * (A3 - A2) + zeta);
    DOUBLES_EQUAL(c, cos_nu, 1e-12);
    int tilted = 0;
    for (const auto& e : find_equilibria(s.p).equilibria) {
      if (std::fabs(std::fabs(e.C_OB(0, 0)) - 1.0) > 1e-9) continue;  // y1 along ±X
      if (std::fabs(std::fabs(e.C_OB(1, 2)) - 1.0) < 1e-9) continue;  // y3 along ±Y: the untilted ones
      DOUBLES_EQUAL(cos_nu, e.C_OB(1, 2), 1e-9);                      // a23 = cos(y3, Y)
      ++tilted;
      const attsim::test::FirmwareResidual r = attsim::test::firmware_residual(s.p, e.C_OB);
      CHECK(r.net_torque <= 1e-12 * s.w2 * A2);
    }
    LONGS_EQUAL(4, tilted);  // y1 = ±X, ν and −ν
  }
}
