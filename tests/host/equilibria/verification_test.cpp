// verification_test.cpp — the firmware's RK4 from each perturbed equilibrium agrees with the linear
// classification: deviations stay small for the stable ones (energy minima and the gyroscopically
// stabilised DeBra–Delp attitude) and grow for the unstable ones.
#include <cmath>

#include "attsim/equilibria/finder.hpp"
#include "attsim/equilibria/verification.hpp"
#include "default_satellite.hpp"

#include "CppUTest/TestHarness.h"

using attsim::equilibria::find_equilibria;
using attsim::equilibria::LinearStability;
using attsim::equilibria::verify_equilibrium;
using attsim::equilibria::VerifyVerdict;

TEST_GROUP(Verification){};

TEST(Verification, GravityGradientTriaxialBodyStableBoundedUnstableGrows) {
  attsim::SimulatorParams<double> p;
  p.inertia = attsim::Vec3<double>(0.03, 0.025, 0.006);
  int bounded = 0, grew = 0;
  for (const auto& e : find_equilibria(p).equilibria) {
    const auto r = verify_equilibrium(p, e);
    CHECK(r.verdict != VerifyVerdict::contradiction);
    CHECK(r.steps >= 20000);
    if (e.linear.stability == LinearStability::stable) {
      CHECK(r.verdict == VerifyVerdict::bounded);
      CHECK(r.max_deviation < 0.01);  // 10× the 1e-3 rad perturbation at most
      ++bounded;
    } else {
      CHECK(r.verdict == VerifyVerdict::grew);
      CHECK(r.max_deviation > 0.5);
      ++grew;
    }
  }
  LONGS_EQUAL(4, bounded);
  LONGS_EQUAL(20, grew);
}

TEST(Verification, GyroscopicallyStableAttitudeStaysBounded) {
  attsim::SimulatorParams<double> p;
  p.inertia = attsim::Vec3<double>(1.0, 0.85, 0.9);  // DeBra–Delp region, see linearization_test
  for (const auto& e : find_equilibria(p).equilibria) {
    if (e.energy_minimum || e.linear.stability != LinearStability::stable) continue;
    const auto r = verify_equilibrium(p, e);
    CHECK(r.verdict == VerifyVerdict::bounded);
  }
}

TEST(Verification, DefaultSatelliteHasNoContradiction) {
  const attsim::SimulatorParams<double> p = attsim::host::default_satellite<double>();
  int stable = 0;
  for (const auto& e : find_equilibria(p).equilibria) {
    const auto r = verify_equilibrium(p, e);
    CHECK(r.verdict != VerifyVerdict::contradiction);
    stable += r.verdict == VerifyVerdict::bounded;
  }
  CHECK(stable >= 1);
}

TEST(Verification, AStableVerdictIsContradictedWhenTheBoundIsBelowThePerturbation) {
  // A bound smaller than the initial offset must be reported as a contradiction: the check can fail.
  attsim::SimulatorParams<double> p;
  p.inertia = attsim::Vec3<double>(0.03, 0.025, 0.006);
  attsim::equilibria::VerifyOptions o;
  o.bound = 1e-4;
  o.orbits = 1;
  for (const auto& e : find_equilibria(p).equilibria)
    if (e.energy_minimum) CHECK(verify_equilibrium(p, e, o).verdict == VerifyVerdict::contradiction);
}
