// maps.cpp — the count map and the branches of maps.hpp.
#include "attsim/equilibria/maps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "attsim/equilibria/axisymmetric.hpp"
#include "attsim/equilibria/error.hpp"
#include "attsim/equilibria/so3.hpp"

namespace attsim::equilibria {
namespace {

void check_range(const char* name, double lo, double hi, int cells) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi))
    throw EquilibriaError(std::string(name) + " range must be finite with min < max");
  if (cells < 1 || cells > 100000) throw EquilibriaError(std::string(name) + " resolution must be in [1, 100000]");
}

// Two equilibria at neighbouring n closer than this [rad] continue one branch.
constexpr double kBranchLink = 0.3;

}  // namespace

FinderOptions map_finder_options() {
  FinderOptions o;
  o.starts = 128;
  return o;
}

std::vector<CountCell> count_map(const CountMapOptions& o) {
  check_range("m", o.m_min, o.m_max, o.m_cells);
  check_range("n", o.n_min, o.n_max, o.n_cells);
  std::vector<CountCell> out;
  out.reserve(static_cast<std::size_t>(o.m_cells) * static_cast<std::size_t>(o.n_cells));
  for (int j = 0; j < o.n_cells; ++j) {
    const double n = o.n_min + (o.n_max - o.n_min) * (j + 0.5) / o.n_cells;
    for (int i = 0; i < o.m_cells; ++i) {
      const double m = o.m_min + (o.m_max - o.m_min) * (i + 0.5) / o.m_cells;
      const EquilibriumSet s = find_equilibria(axisymmetric_satellite(m, n), o.finder);
      CountCell c;
      c.m = m;
      c.n = n;
      c.count = static_cast<int>(s.equilibria.size());
      c.degenerate_sets = static_cast<int>(s.degenerate.size());
      c.morse_check_passed = s.morse_check_passed;
      out.push_back(c);
    }
  }
  return out;
}

std::vector<BranchPoint> branches(const BranchOptions& o) {
  if (!std::isfinite(o.m)) throw EquilibriaError("m must be finite");
  check_range("n", o.n_min, o.n_max, o.samples);
  std::vector<BranchPoint> out;
  std::vector<BranchPoint> previous;
  int next_label = 0;
  for (int j = 0; j < o.samples; ++j) {
    const double n = o.n_min + (o.n_max - o.n_min) * (j + 0.5) / o.samples;
    const attsim::SimulatorParams<double> p = axisymmetric_satellite(o.m, n);
    const double A_minus_B = p.inertia(0) - p.inertia(1);
    const EquilibriumSet s = find_equilibria(p, o.finder);
    std::vector<BranchPoint> current;
    for (const Equilibrium& e : s.equilibria) {
      BranchPoint b;
      b.n = n;
      b.equilibrium = e;
      b.case_id = axisymmetric_case(e.C_OB);
      b.paper_condition = paper_sufficient_condition(b.case_id, e.C_OB(0, 0), o.m, A_minus_B);
      b.rederived_condition = positive_definite_condition(b.case_id, e.C_OB(0, 0), o.m, A_minus_B);
      b.branch = -1;
      current.push_back(b);
    }
    // Continuation: link the closest pairs (current, previous) first, each at most once, within kBranchLink.
    struct Link {
      double d;
      std::size_t cur, prev;
    };
    std::vector<Link> links;
    for (std::size_t a = 0; a < current.size(); ++a)
      for (std::size_t k = 0; k < previous.size(); ++k) {
        const double d = rotation_distance(current[a].equilibrium.C_OB, previous[k].equilibrium.C_OB);
        if (d < kBranchLink) links.push_back({d, a, k});
      }
    std::sort(links.begin(), links.end(), [](const Link& x, const Link& y) { return x.d < y.d; });
    std::vector<bool> taken(previous.size(), false);
    for (const Link& l : links) {
      if (current[l.cur].branch >= 0 || taken[l.prev]) continue;
      current[l.cur].branch = previous[l.prev].branch;
      taken[l.prev] = true;
    }
    for (BranchPoint& b : current)
      if (b.branch < 0) b.branch = next_label++;
    out.insert(out.end(), current.begin(), current.end());
    previous = current;
  }
  return out;
}

namespace {

// Numbers of case-1 and case-2 equilibria at (m, n).
std::pair<int, int> case_counts(double m, double n, const FinderOptions& o) {
  int c1 = 0, c2 = 0;
  for (const Equilibrium& e : find_equilibria(axisymmetric_satellite(m, n), o).equilibria) {
    const int c = axisymmetric_case(e.C_OB);
    c1 += c == 1;
    c2 += c == 2;
  }
  return {c1, c2};
}

}  // namespace

std::vector<Bifurcation> bifurcations(const BranchOptions& o, const std::vector<BranchPoint>& points,
                                      double tolerance) {
  // Counts per sampled n, in order.
  std::vector<std::pair<double, int>> counts;
  for (const BranchPoint& b : points) {
    if (counts.empty() || counts.back().first != b.n)
      counts.emplace_back(b.n, 1);
    else
      ++counts.back().second;
  }
  std::vector<Bifurcation> out;
  for (std::size_t k = 1; k < counts.size(); ++k) {
    if (counts[k].second == counts[k - 1].second) continue;
    double lo = counts[k - 1].first, hi = counts[k].first;
    if (lo < 0.0 && hi > 0.0) continue;  // across n = 0, where A − B changes sign: not a fold
    const auto total = [&](double n) {
      const auto c = case_counts(o.m, n, o.finder);
      return c.first + c.second;
    };
    const int c_lo = total(lo);
    while (hi - lo > tolerance) {
      const double mid = 0.5 * (lo + hi);
      (total(mid) == c_lo ? lo : hi) = mid;
    }
    Bifurcation b;
    b.n = 0.5 * (lo + hi);
    const auto a = case_counts(o.m, lo, o.finder), z = case_counts(o.m, hi, o.finder);
    const bool one = a.first != z.first, two = a.second != z.second;
    // The bisection keeps a count change between lo and hi, so `two` holds in the second test whenever
    // the first fails; it stays written out so the three cases read symmetrically.
    // cppcheck-suppress knownConditionTrueFalse
    b.case_id = one && !two ? 1 : (two && !one ? 2 : 0);
    const bool inner_is_lo = std::fabs(lo) < std::fabs(hi);
    b.count_inner = inner_is_lo ? a.first + a.second : z.first + z.second;
    b.count_outer = inner_is_lo ? z.first + z.second : a.first + a.second;
    out.push_back(b);
  }
  return out;
}

}  // namespace attsim::equilibria
