// convergence_test.cpp — `attsim converge`'s computation on converge.toml: the firmware RK4's observed
// order per halving of dt, against the reference, lies in [3.8, 4.2] wherever the errors are above
// the round-off floor, and at least three halvings are.
#include <string>

#include "cli/convergence.hpp"
#include "scenario/scenario_loader.hpp"

#include "CppUTest/TestHarness.h"

TEST_GROUP(Convergence){};

TEST(Convergence, ObservedOrderOfTheFirmwareRk4IsFour) {
  const attsim::host::LoadResult r = attsim::host::load_scenario_file(ATTSIM_CONVERGE_SCENARIO);
  CHECK_TEXT(r.ok(), r.error.c_str());
  const attsim::cli::Convergence c = attsim::cli::converge_scenario(*r.scenario, 5, attsim::host::Scalar::float64);
  CHECK(c.status == attsim::Status::ok);
  CHECK_EQUAL(6u, c.dt.size());
  CHECK_EQUAL(5u, c.order.size());
  DOUBLES_EQUAL(0.125, c.dt.back(), 0.0);
  int counted = 0;
  for (std::size_t k = 0; k < c.order.size(); ++k) {
    UT_PRINT(StringFromFormat("measured: dt %g -> %g s: order %.3f%s", c.dt[k], c.dt[k + 1], c.order[k],
                              c.above_floor[k] ? "" : " (at the floor, not counted)")
                 .asCharString());
    if (!c.above_floor[k]) continue;
    ++counted;
    CHECK_TEXT(c.order[k] >= 3.8 && c.order[k] <= 4.2, std::to_string(c.order[k]).c_str());
  }
  CHECK(counted >= 3);
  // The errors are real: the coarsest step is visibly wrong, so the orders are not ratios of noise.
  CHECK(c.max_angle_error_rad.front() > 1e-7);
}

TEST(Convergence, AFloatRunIsFlaggedAtItsRoundOffFloor) {
  // In float the same halvings reach eps_float · N at once: the flag must say so rather than report
  // a meaningless "order".
  const attsim::host::LoadResult r = attsim::host::load_scenario_file(ATTSIM_CONVERGE_SCENARIO);
  CHECK_TEXT(r.ok(), r.error.c_str());
  const attsim::cli::Convergence c = attsim::cli::converge_scenario(*r.scenario, 5, attsim::host::Scalar::float32);
  CHECK(c.status == attsim::Status::ok);
  for (std::size_t k = 0; k < c.above_floor.size(); ++k) CHECK(!c.above_floor[k]);
}
