// axisymmetric_test.cpp — paper 2 (Sarychev–Gutnik) reproduced by the numeric finder: the closed forms of
// its quartics (14) and (19) (docs/model.md §6), the counts 16/12/8 on both sides of both astroids, the
// bifurcation values the paper quotes, and its sufficient conditions (27)/(30) against the second variation.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "attsim/equilibria/axisymmetric.hpp"
#include "attsim/equilibria/finder.hpp"
#include "attsim/equilibria/so3.hpp"
#include "attsim/equilibria/verification.hpp"
#include "support/random_attitude.hpp"

#include "CppUTest/TestHarness.h"

using attsim::equilibria::EquilibriumSet;
using attsim::equilibria::find_equilibria;
using Eigen::Matrix3d;

namespace {

// The satellite of paper 2 built here from its own definitions: B = C, h = −Q r_cp / ω0²,
// m = h1/(A − B), n = sqrt(h2² + h3²)/(A − B), (h2, h3) ∝ (cos θ, sin θ).
struct Paper2 {
  double m, n, theta;
  attsim::SimulatorParams<double> p;
  double A_minus_B;
};

Paper2 paper2(double m, double n, double theta = 0.7) {
  Paper2 s{m, n, theta, {}, 0.0};
  const double B = 0.025;
  s.A_minus_B = n < 0 ? -0.007 : 0.007;
  s.p.inertia = attsim::Vec3<double>(B + s.A_minus_B, B, B);
  s.p.orbit.radius = 6378137.0 + 600e3;
  s.p.aero.enabled = true;
  s.p.aero.force = 3e-6;
  const double w2 = s.p.orbit.rate() * s.p.orbit.rate();
  const double root = n * s.A_minus_B;  // sqrt(h2² + h3²) > 0
  const Eigen::Vector3d h(m * s.A_minus_B, root * std::cos(theta), root * std::sin(theta));
  s.p.aero.r_cp_B = -h * w2 / s.p.aero.force;
  return s;
}

// Real roots in [−1, 1] of c4 x⁴ + c3 x³ + c2 x² + c1 x + c0 (companion matrix, then Newton polish).
std::vector<double> real_roots(double c4, double c3, double c2, double c1, double c0) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
  M(0, 0) = -c3 / c4, M(0, 1) = -c2 / c4, M(0, 2) = -c1 / c4, M(0, 3) = -c0 / c4;
  M(1, 0) = M(2, 1) = M(3, 2) = 1.0;
  Eigen::EigenSolver<Eigen::Matrix4d> es(M, false);
  std::vector<double> out;
  for (int i = 0; i < 4; ++i) {
    const std::complex<double> z = es.eigenvalues()(i);
    if (std::fabs(z.imag()) > 1e-7) continue;
    double x = z.real();
    for (int k = 0; k < 4; ++k) {
      const double f = (((c4 * x + c3) * x + c2) * x + c1) * x + c0;
      const double d = ((4 * c4 * x + 3 * c3) * x + 2 * c2) * x + c1;
      if (d != 0) x -= f / d;
    }
    if (std::fabs(x) <= 1.0 + 1e-12) out.push_back(std::max(-1.0, std::min(1.0, x)));
  }
  return out;
}

Matrix3d rows(double a11, double a12, double a13, double a21, double a22, double a23, double a31, double a32, double a33) {
  Matrix3d C;
  C << a11, a12, a13, a21, a22, a23, a31, a32, a33;
  return C;
}

// Every equilibrium of paper 2's closed form: two per real root of each quartic.
std::vector<Matrix3d> closed_form(double m, double n, double theta) {
  std::vector<Matrix3d> out;
  const double ct = std::cos(theta), st = std::sin(theta);
  // Case 1 (a21 = 0): 9x⁴ + 6m x³ + (m² + n² − 9) x² − 6m x − m² = 0; a22 = s sinθ, a23 = −s cosθ,
  // a31 = −s n x/(m + 3x), a12 = a23 a31, a13 = −a22 a31, a32 = −a23 a11, a33 = a22 a11.
  for (double x : real_roots(9, 6 * m, m * m + n * n - 9, -6 * m, -m * m))
    for (double s : {1.0, -1.0}) {
      const double a22 = s * st, a23 = -s * ct, a31 = -s * n * x / (m + 3 * x);
      out.push_back(rows(x, a23 * a31, -a22 * a31, 0.0, a22, a23, a31, -a23 * x, a22 * x));
    }
  // Case 2 (a31 = 0): x⁴ − 2m x³ + (m² + n² − 1) x² + 2m x − m² = 0; a32 = s sinθ, a33 = −s cosθ,
  // a21 = s n x/(m − x), a12 = −a33 a21, a13 = a32 a21, a22 = a33 a11, a23 = −a32 a11.
  for (double x : real_roots(1, -2 * m, m * m + n * n - 1, 2 * m, -m * m))
    for (double s : {1.0, -1.0}) {
      const double a32 = s * st, a33 = -s * ct, a21 = s * n * x / (m - x);
      out.push_back(rows(x, -a33 * a21, a32 * a21, a21, a33 * x, -a32 * x, 0.0, a32, a33));
    }
  return out;
}

int expected_count(double m, double n) {
  const double r = std::cbrt(m * m) + std::cbrt(n * n);
  return r < 1.0 ? 16 : (r < std::cbrt(9.0) ? 12 : 8);
}

int count(double m, double n) { return static_cast<int>(find_equilibria(paper2(m, n).p).equilibria.size()); }

// The n in (lo, hi) where the numeric count drops from count(lo) to count(hi), by bisection: 16 halvings
// of the 0.04 bracket below leave it 6.1e-7 wide, well inside the 1e-5 to which the astroid is checked.
double bisect_count_change(double m, double lo, double hi) {
  const int c_lo = count(m, lo);
  CHECK(count(m, hi) < c_lo);
  for (int k = 0; k < 16; ++k) {
    const double mid = 0.5 * (lo + hi);
    (count(m, mid) == c_lo ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

int case_count(double m, double n, int which) {
  int k = 0;
  for (const auto& e : find_equilibria(paper2(m, n).p).equilibria)
    k += attsim::equilibria::axisymmetric_case(e.C_OB, 1e-9) == which;
  return k;
}

}  // namespace

TEST_GROUP(Paper2){};

TEST(Paper2, NumericEquilibriaAreExactlyTheClosedFormsOfQuartics14And19) {
  attsim::test::Random rng(31);
  int points = 0;
  while (points < 60) {
    const double m = rng.uniform(-4, 4), n = rng.uniform(-4, 4), theta = rng.uniform(0, 2 * M_PI);
    const double r = std::cbrt(m * m) + std::cbrt(n * n);
    // Away from the astroids (double roots) and from n = 0 (degenerate).
    if (std::fabs(r - 1.0) < 0.03 || std::fabs(r - std::cbrt(9.0)) < 0.03 || std::fabs(n) < 0.05) continue;
    ++points;
    const Paper2 s = paper2(m, n, theta);
    const EquilibriumSet found = find_equilibria(s.p);
    const std::vector<Matrix3d> expected = closed_form(m, n, theta);
    LONGS_EQUAL(expected_count(m, n), expected.size());
    LONGS_EQUAL(expected.size(), found.equilibria.size());
    for (const Matrix3d& C : expected) {
      CHECK(std::fabs(C.determinant() - 1.0) < 1e-12);
      CHECK((C * C.transpose() - Matrix3d::Identity()).norm() < 1e-12);
      int matches = 0;
      for (const auto& e : found.equilibria) matches += attsim::equilibria::rotation_distance(C, e.C_OB) < 1e-8;
      LONGS_EQUAL(1, matches);
    }
  }
}

TEST(Paper2, Counts16And12And8HoldOnBothSidesOfBothAstroids) {
  const double a3 = std::cbrt(9.0);  // 3^(2/3)
  for (double m : {0.1, 0.25, 0.5, 0.75, 1.5, 2.0, 2.8}) {
    for (double sm : {1.0, -1.0}) {
      for (double sn : {1.0, -1.0}) {
        const double mm = sm * m, m23 = std::cbrt(m * m);
        if (m < 1.0) {
          const double n1 = std::pow(1.0 - m23, 1.5);
          LONGS_EQUAL(16, count(mm, sn * (n1 - 0.01)));
          LONGS_EQUAL(12, count(mm, sn * (n1 + 0.01)));
        }
        const double n2 = std::pow(a3 - m23, 1.5);
        LONGS_EQUAL(12, count(mm, sn * (n2 - 0.01)));
        LONGS_EQUAL(8, count(mm, sn * (n2 + 0.01)));
      }
    }
  }
  // Along n = const too: crossing the astroids in m.
  // Along n = 0.2 (astroids at |m| = (1 − 0.2^(2/3))^(3/2) = 0.534 and (3^(2/3) − 0.2^(2/3))^(3/2) = 2.291).
  LONGS_EQUAL(16, count(0.50, 0.2));
  LONGS_EQUAL(12, count(0.57, 0.2));
  LONGS_EQUAL(12, count(-2.25, 0.2));
  LONGS_EQUAL(8, count(-2.33, 0.2));
}

TEST(Paper2, BifurcationValuesQuotedByThePaper) {
  // (m, n as quoted, which case loses four equilibria there). The quotes are checked to one unit in their
  // last digit: 0.345 for m = 2 is the astroid's 0.34582 cut short, not rounded.
  struct Quote {
    double m, n;
    double last_digit;
    int lost_case;
  };
  const Quote quotes[] = {{0.25, 0.468, 1e-3, 2},  {0.25, 2.184, 1e-3, 1}, {2.0, 0.345, 1e-3, 1},
                          {0.5, 0.225, 1e-3, 2},   {-0.5, 1.746, 1e-3, 1}, {0.75, 0.073, 1e-3, 2},
                          {-0.75, 1.405, 1e-3, 1}, {1.0, 1.1225, 1e-4, 1}};
  for (const Quote& q : quotes) {
    const double n = bisect_count_change(q.m, q.n - 0.02, q.n + 0.02);
    DOUBLES_EQUAL(q.n, n, q.last_digit);
    // The astroid that paper 2 derives: n = (1 − m^(2/3))^(3/2) for case 2, (3^(2/3) − m^(2/3))^(3/2) for case 1.
    const double m23 = std::cbrt(q.m * q.m);
    const double astroid = q.lost_case == 2 ? std::pow(1.0 - m23, 1.5) : std::pow(std::cbrt(9.0) - m23, 1.5);
    DOUBLES_EQUAL(astroid, n, 1e-5);
    LONGS_EQUAL(case_count(q.m, q.n - 0.01, q.lost_case) - 4, case_count(q.m, q.n + 0.01, q.lost_case));
  }
}

// Paper 2's coefficients (26) and (29) give, with x = a11 and |x| < 1 (the second variation is block
// diagonal: α alone and (β, γ) in case 1; β alone and (α, γ) in case 2):
//   case 1: A_αα/(A−B) = (3x³ + m)/x,  A_ββ/(A−B) = 3x² + m x − 4,  det/(A−B)² = −4 (3x + m)(1 − x²)/x
//   case 2: A_αα/(A−B) = (x(4x² − 1) + m)/x,  A_ββ/(A−B) = (m − x³)/x,  det/(A−B)² = 4 (m − x)(1 − x²) x
// The printed (27)/(30) keep the first two and replace the determinant by the sign of A − B.
struct Conditions {
  bool printed;     // (27) or (30) as printed
  bool definite;    // all three, the second variation positive definite
  double margin;    // smallest |expression| involved, to skip equilibria on a boundary
};

Conditions conditions(bool case1, double x, double m, double AB) {
  Conditions c{};
  if (case1) {
    const double f1 = x * (m + 3 * x * x * x), f2 = 3 * x * x + m * x - 4, f3 = x * (3 * x + m);
    c.printed = AB < 0 && f1 < 0 && f2 < 0;
    c.definite = c.printed && f3 < 0;
    c.margin = std::min({std::fabs(f1), std::fabs(f2), std::fabs(f3)});
  } else {
    const double f1 = x * (x * (4 * x * x - 1) + m), f2 = x * (m - x * x * x), f3 = x * (m - x);
    c.printed = AB > 0 && f1 > 0 && f2 > 0;
    c.definite = c.printed && f3 > 0;
    c.margin = std::min({std::fabs(f1), std::fabs(f2), std::fabs(f3)});
  }
  return c;
}

TEST(Paper2, SecondVariationFromCoefficients26And29AgreesWithTheNumericHessian) {
  attsim::test::Random rng(32);
  int checked = 0, minima = 0, printed_only = 0;
  for (int k = 0; k < 80; ++k) {
    const double m = rng.uniform(-5, 5), n = rng.uniform(-6, 6);
    if (std::fabs(n) < 0.05) continue;
    const Paper2 s = paper2(m, n, rng.uniform(0, 2 * M_PI));
    for (const auto& e : find_equilibria(s.p).equilibria) {
      const double x = e.C_OB(0, 0);
      const bool case1 = std::fabs(e.C_OB(1, 0)) < 1e-9, case2 = std::fabs(e.C_OB(2, 0)) < 1e-9;
      CHECK(case1 != case2);
      const Conditions c = conditions(case1, x, m, s.A_minus_B);
      if (c.margin < 1e-6) continue;  // on a stability boundary
      CHECK_EQUAL(c.definite, e.energy_minimum);
      CHECK_EQUAL(c.definite, attsim::equilibria::positive_definite_condition(case1 ? 1 : 2, x, m, s.A_minus_B));
      CHECK_EQUAL(c.printed, attsim::equilibria::paper_sufficient_condition(case1 ? 1 : 2, x, m, s.A_minus_B));
      if (e.energy_minimum) CHECK(c.printed);  // the printed conditions are necessary
      ++checked;
      minima += e.energy_minimum;
      printed_only += c.printed && !e.energy_minimum;
    }
  }
  CHECK(checked > 500);
  CHECK(minima > 50);
  CHECK(printed_only > 0);  // ... but not sufficient
}

TEST(Paper2, AnEquilibriumMeetingThePrintedCondition27IsUnstable) {
  // m = 0.3183, n = −1.1774: the case-1 equilibria with a11 ≈ −0.1765 satisfy (27) as printed, but
  // a11 (3 a11 + m) = 0.037 > 0: the second variation has a negative direction (index 1), the
  // linearisation a real positive eigenvalue, and the firmware's RK4 run leaves the equilibrium.
  const double m = 0.3183, n = -1.1774;
  const Paper2 s = paper2(m, n);
  int seen = 0;
  for (const auto& e : find_equilibria(s.p).equilibria) {
    const double x = e.C_OB(0, 0);
    if (std::fabs(e.C_OB(1, 0)) > 1e-9 || std::fabs(x + 0.1765) > 1e-3) continue;
    ++seen;
    CHECK(conditions(true, x, m, s.A_minus_B).printed);
    CHECK_FALSE(e.energy_minimum);
    LONGS_EQUAL(1, e.morse_index);
    CHECK(e.linear.stability == attsim::equilibria::LinearStability::unstable);
    const auto r = attsim::equilibria::verify_equilibrium(s.p, e);
    CHECK(r.verdict == attsim::equilibria::VerifyVerdict::grew);
    CHECK(r.max_deviation > 0.5);
  }
  LONGS_EQUAL(2, seen);
}

TEST(Paper2, LibrarySatelliteHasTheRequestedParameters) {
  for (double m : {-2.0, 0.3}) {
    for (double n : {-1.5, 0.7}) {
      const attsim::SimulatorParams<double> p = attsim::equilibria::axisymmetric_satellite(m, n);
      const double AB = p.inertia(0) - p.inertia(1), w2 = p.orbit.rate() * p.orbit.rate();
      DOUBLES_EQUAL(p.inertia(1), p.inertia(2), 0.0);
      const Eigen::Vector3d h = -p.aero.force * Eigen::Vector3d(p.aero.r_cp_B) / w2;
      DOUBLES_EQUAL(m, h(0) / AB, 1e-12);
      DOUBLES_EQUAL(n, std::hypot(h(1), h(2)) / AB, 1e-12);
      LONGS_EQUAL(expected_count(m, n), find_equilibria(p).equilibria.size());
    }
  }
}
