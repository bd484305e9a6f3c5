// maps_test.cpp — the count map and branches of paper 2 (Figs. 4–23) from the numeric finder.
#include <cmath>
#include <map>
#include <set>

#include "attsim/equilibria/error.hpp"
#include "attsim/equilibria/maps.hpp"

#include "CppUTest/TestHarness.h"

using namespace attsim::equilibria;

TEST_GROUP(Maps){};

TEST(Maps, CountMapIs16InsideTheInnerAstroid12Between8Outside) {
  CountMapOptions o;
  o.m_cells = o.n_cells = 10;  // 100 cells over [−4, 4]²
  const std::vector<CountCell> cells = count_map(o);
  LONGS_EQUAL(100, cells.size());
  int checked = 0;
  for (const CountCell& c : cells) {
    const double r = std::cbrt(c.m * c.m) + std::cbrt(c.n * c.n);
    CHECK(c.morse_check_passed);
    LONGS_EQUAL(0, c.degenerate_sets);
    if (std::fabs(r - 1.0) < 0.02 || std::fabs(r - std::cbrt(9.0)) < 0.02) continue;
    LONGS_EQUAL(r < 1.0 ? 16 : (r < std::cbrt(9.0) ? 12 : 8), c.count);
    ++checked;
  }
  CHECK(checked > 90);
}

TEST(Maps, BranchesAreContinuousAndTheirConditionsMatchTheEnergyMinima) {
  BranchOptions o;
  o.m = 0.25;
  o.samples = 120;  // n over [−6, 6] in steps of 0.1
  const std::vector<BranchPoint> pts = branches(o);
  std::map<int, std::vector<const BranchPoint*>> by_branch;
  std::map<double, int> per_n;
  for (const BranchPoint& b : pts) {
    by_branch[b.branch].push_back(&b);
    ++per_n[b.n];
    CHECK(b.case_id == 1 || b.case_id == 2);
    CHECK_EQUAL(b.rederived_condition, b.equilibrium.energy_minimum);
    if (b.equilibrium.energy_minimum) CHECK(b.paper_condition);
  }
  // At m = 0.25: 16 equilibria for |n| < 0.468, 12 up to 2.184, 8 beyond.
  for (const auto& [n, k] : per_n) {
    const double a = std::fabs(n);
    if (std::fabs(a - 0.468) < 0.06 || std::fabs(a - 2.184) < 0.06) continue;
    LONGS_EQUAL(a < 0.468 ? 16 : (a < 2.184 ? 12 : 8), k);
  }
  // Each branch moves a11 smoothly (steps of 0.1 in n) and keeps its case.
  for (const auto& [id, v] : by_branch) {
    for (std::size_t i = 1; i < v.size(); ++i) {
      CHECK(v[i]->case_id == v[0]->case_id);
      CHECK(std::fabs(v[i]->equilibrium.C_OB(0, 0) - v[i - 1]->equilibrium.C_OB(0, 0)) < 0.3);
    }
  }
}

TEST(Maps, BadRangesAreRejectedNamingTheParameter) {
  CountMapOptions o;
  o.m_min = 2.0;
  o.m_max = 1.0;
  try {
    count_map(o);
    FAIL("an empty m range was accepted");
  } catch (const EquilibriaError& e) {
    CHECK(std::string(e.what()).rfind("m range", 0) == 0);
  }
  BranchOptions b;
  b.samples = 0;
  try {
    branches(b);
    FAIL("zero samples were accepted");
  } catch (const EquilibriaError& e) {
    CHECK(std::string(e.what()).find("n resolution") != std::string::npos);
  }
}

TEST(Maps, BifurcationsAtFixedMLieOnTheAstroids) {
  BranchOptions o;
  o.m = 0.25;
  o.samples = 48;
  const std::vector<Bifurcation> f = bifurcations(o, branches(o), 1e-7);
  LONGS_EQUAL(4, f.size());
  const double m23 = std::cbrt(o.m * o.m);
  const double inner = std::pow(1.0 - m23, 1.5), outer = std::pow(std::cbrt(9.0) - m23, 1.5);
  for (const Bifurcation& b : f) {
    const bool is_inner = std::fabs(b.n) < 1.0;
    DOUBLES_EQUAL(is_inner ? inner : outer, std::fabs(b.n), 1e-6);
    LONGS_EQUAL(is_inner ? 2 : 1, b.case_id);
    LONGS_EQUAL(is_inner ? 16 : 12, b.count_inner);
    LONGS_EQUAL(is_inner ? 12 : 8, b.count_outer);
  }
}
