// report_test.cpp — the JSON and CSV renderings carry the contract's keys and the finder's numbers.
#include <cmath>
#include <cstdlib>
#include <string>

#include "attsim/equilibria/finder.hpp"
#include "attsim/equilibria/report.hpp"

#include "CppUTest/TestHarness.h"

using namespace attsim::equilibria;

namespace {
int occurrences(const std::string& s, const std::string& what) {
  int k = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++k;
  return k;
}
}  // namespace

TEST_GROUP(Report){};

TEST(Report, JsonHasEveryKeyOncePerEquilibrium) {
  attsim::SimulatorParams<double> p;
  p.inertia = attsim::Vec3<double>(0.03, 0.025, 0.006);
  const EquilibriumSet s = find_equilibria(p);
  const std::string j = equilibria_json(s);
  CHECK(j.rfind("{\"equilibria\": [", 0) == 0);
  for (const char* key : {"\"angles_deg\"", "\"C_OB\"", "\"residual_torque\"", "\"energy_minimum\"",
                          "\"linear_stability\"", "\"eigenvalues\""})
    LONGS_EQUAL(24, occurrences(j, key));
  LONGS_EQUAL(4, occurrences(j, "\"energy_minimum\": true"));
  LONGS_EQUAL(20, occurrences(j, "\"linear_stability\": \"unstable\""));
  CHECK(j.find("\"count\": 24") != std::string::npos);
  CHECK(j.find("nan") == std::string::npos);
}

TEST(Report, TableAndCsvHaveOneLinePerItem) {
  attsim::SimulatorParams<double> p;
  p.inertia = attsim::Vec3<double>(0.03, 0.025, 0.006);
  const EquilibriumSet s = find_equilibria(p);
  LONGS_EQUAL(2 + 24, occurrences(equilibria_table(s), "\n"));
  CountMapOptions o;
  o.m_cells = 3;
  o.n_cells = 2;
  LONGS_EQUAL(1 + 6, occurrences(count_map_csv(count_map(o)), "\n"));
}
