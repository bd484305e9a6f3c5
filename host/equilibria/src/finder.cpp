// finder.cpp — Newton's method on SO(3) from spread starts, deduplication, isolation test, Morse check.
#include "attsim/equilibria/finder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "attsim/equilibria/so3.hpp"
#include "attsim/math/angles.hpp"

namespace attsim::equilibria {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Solver = Eigen::SelfAdjointEigenSolver<Matrix3d>;

// Step length along a null direction for the isolation test, and the tracing step of a family [rad].
constexpr double kIsolationStep = 1e-2;
constexpr double kTraceStep = 0.05;
// A corrected point counts as critical (on a family) when |∇V| ≤ this · scale. An isolated fold leaves
// a residual near ½ c δ² ≈ 5e-5 · scale at δ = kIsolationStep, with c the third derivative (≈ scale); a
// family leaves round-off, and a point whose Hessian is below singular_tolerance leaves at most ~λ δ.
constexpr double kFamilyTolerance = 1e-11;

// A found critical point, as the search goes.
struct Found {
  Matrix3d C;             // attitude
  double capture = 0.0;   // [rad] Newton iterates this close (with a short step) are taken to end here
  int hits = 1;           // starts that ended here
};

// The Newton step −Σ (v_k·g)/λ_k v_k over eigen-directions k not in the `skip` smallest-|λ| ones, each
// component limited to `limit` [rad]. Limiting per eigen-direction (not the whole step) keeps the full
// Newton correction across stiff directions when a weak one asks for a long step: the iterate settles on
// the valley floor and walks along the valley to its nearest critical point.
Vector3d newton_step(const Vector3d& g, const Solver& es, double floor, int skip,
                     double limit = std::numeric_limits<double>::infinity()) {
  std::array<int, 3> order{0, 1, 2};
  const Vector3d& lam = es.eigenvalues();
  std::sort(order.begin(), order.end(), [&](int a, int b) { return std::fabs(lam(a)) < std::fabs(lam(b)); });
  Vector3d phi = Vector3d::Zero();
  for (int j = skip; j < 3; ++j) {
    const int k = order[static_cast<std::size_t>(j)];
    double l = lam(k);
    if (std::fabs(l) < floor) l = (l < 0.0 ? -floor : floor);
    const Vector3d v = es.eigenvectors().col(k);
    const double c = -v.dot(g) / l;
    phi += std::max(-limit, std::min(limit, c)) * v;
  }
  return phi;
}

enum class Outcome { converged, captured, failed };

// Newton from C (updated in place). `captured` is the index of the found point it ran into, if any.
Outcome newton(const OrbitalPotential& V, Matrix3d& C, const FinderOptions& o, const std::vector<Found>& known,
               bool use_capture, std::size_t& captured) {
  const double tol = o.gradient_tolerance * V.scale;
  const double floor = 1e-14 * V.scale;
  Vector3d g;
  Matrix3d H;
  for (int it = 0; it < o.max_iterations; ++it) {
    V.derivatives(C, g, H);
    if (g.norm() <= tol) {
      // Polish: a few full Newton steps while they still reduce the gradient.
      for (int k = 0; k < 3; ++k) {
        Solver es;
        es.computeDirect(H);
        const Matrix3d trial = reorthonormalize(C * rotation_exp(newton_step(g, es, floor, 0)));
        const Vector3d g_trial = V.gradient(trial);
        if (!(g_trial.norm() < g.norm())) break;
        C = trial;
        V.derivatives(C, g, H);
      }
      return Outcome::converged;
    }
    Solver es;
    es.computeDirect(H);
    const Vector3d phi = newton_step(g, es, floor, 0, o.max_step);
    const double step = phi.norm();
    if (!std::isfinite(step)) return Outcome::failed;
    C = reorthonormalize(C * rotation_exp(phi));
    if (use_capture && step < 1e-2) {
      for (std::size_t k = 0; k < known.size(); ++k) {
        if (known[k].capture > 0.0 && within_angle(C, known[k].C, known[k].capture)) {
          captured = k;
          return Outcome::captured;
        }
      }
    }
  }
  return Outcome::failed;
}

// Newton across the `skip` null directions only (they are left free) until the step is below step_tol
// [rad]; returns |∇V| at the result.
double correct_across(const OrbitalPotential& V, Matrix3d& C, int skip, double step_tol = 1e-12) {
  const double floor = 1e-14 * V.scale;
  Vector3d g;
  Matrix3d H;
  for (int it = 0; it < 30; ++it) {
    V.derivatives(C, g, H);
    Solver es;
    es.computeDirect(H);
    const Vector3d phi = newton_step(g, es, floor, skip);
    if (!std::isfinite(phi.norm())) break;
    C = reorthonormalize(C * rotation_exp(phi));
    if (phi.norm() < step_tol) break;  // quadratic convergence: the next step is far smaller
  }
  return V.gradient(C).norm();
}

// Eigen-directions of ∇²V at C with |λ| ≤ tol · scale, as columns.
std::vector<Vector3d> null_directions(const OrbitalPotential& V, const Matrix3d& C, double tol) {
  Vector3d g;
  Matrix3d H;
  V.derivatives(C, g, H);
  const Solver es(H);
  std::vector<Vector3d> out;
  for (int k = 0; k < 3; ++k)
    if (std::fabs(es.eigenvalues()(k)) <= tol * V.scale) out.push_back(es.eigenvectors().col(k));
  return out;
}

// True when C lies on a non-isolated family of critical points along each of its null directions.
bool on_family(const OrbitalPotential& V, const Matrix3d& C, const std::vector<Vector3d>& nulls) {
  const int d = static_cast<int>(nulls.size());
  for (const Vector3d& v : nulls) {
    for (double s : {1.0, -1.0}) {
      Matrix3d Cp = reorthonormalize(C * rotation_exp(s * kIsolationStep * v));
      if (!(correct_across(V, Cp, d) <= kFamilyTolerance * V.scale)) return false;
    }
  }
  return true;
}

// Follows a one-dimensional family from C0 in both directions; returns the points visited.
std::vector<Matrix3d> trace_family(const OrbitalPotential& V, const Matrix3d& C0, double sing_tol, bool& closed) {
  std::vector<Matrix3d> pts{C0};
  closed = false;
  const int max_steps = static_cast<int>(4.0 * M_PI / kTraceStep);
  for (double dir : {1.0, -1.0}) {
    Matrix3d C = C0;
    std::vector<Vector3d> n0 = null_directions(V, C0, sing_tol);
    if (n0.size() != 1) break;
    Vector3d v = dir * n0[0];
    for (int k = 0; k < max_steps; ++k) {
      Matrix3d Cc = reorthonormalize(C * rotation_exp(kTraceStep * v));
      if (!(correct_across(V, Cc, 1) <= kFamilyTolerance * V.scale)) break;
      pts.push_back(Cc);
      if (k >= 2 && within_angle(Cc, C0, 0.75 * kTraceStep)) {
        closed = true;
        break;
      }
      const std::vector<Vector3d> n = null_directions(V, Cc, sing_tol);
      if (n.size() != 1) break;
      v = n[0].dot(v) < 0.0 ? Vector3d(-n[0]) : n[0];
      C = Cc;
    }
    if (closed) break;
  }
  return pts;
}

// A valley is weak while its smallest |λ| is below this fraction of the next one.
constexpr double kWeakRatio = 0.03;

// Follows the valley along the weakest Hessian direction from the critical point C0, both ways, for up to
// one turn; wherever the gradient along the valley changes sign, Newton is run. Returns what it converged to.
// `visited` receives the valley points, so that critical points on the same valley need not be followed again.
std::vector<Matrix3d> follow_weak_valley(const OrbitalPotential& V, const Matrix3d& C0, const FinderOptions& o,
                                         std::vector<Matrix3d>& visited) {
  std::vector<Matrix3d> out;
  visited.clear();
  auto weakest = [&](const Matrix3d& C, Vector3d& v, Vector3d& g) {
    Matrix3d H;
    V.derivatives(C, g, H);
    Solver es;
    es.computeDirect(H);
    Vector3d a = es.eigenvalues().cwiseAbs();
    int k = 0;
    a.minCoeff(&k);
    double next = std::numeric_limits<double>::infinity();
    for (int j = 0; j < 3; ++j)
      if (j != k) next = std::min(next, a(j));
    v = es.eigenvectors().col(k);
    return a(k) < kWeakRatio * next;
  };
  Vector3d v0, g0;
  if (!weakest(C0, v0, g0)) return out;
  const int max_steps = static_cast<int>(2.0 * M_PI / kTraceStep) + 1;
  bool closed = false;
  for (double dir : {1.0, -1.0}) {
    if (closed) break;
    Matrix3d C = C0;
    Vector3d v = dir * v0;
    double s_prev = 0.0;
    for (int k = 0; k < max_steps; ++k) {
      Matrix3d Cc = reorthonormalize(C * rotation_exp(kTraceStep * v));
      correct_across(V, Cc, 1, 1e-7);
      Vector3d vn, g;
      if (!weakest(Cc, vn, g)) break;
      visited.push_back(Cc);
      if (vn.dot(v) < 0.0) vn = -vn;
      const double s = vn.dot(g);
      if (k > 0 && s * s_prev < 0.0) {
        Matrix3d Cn = Cc;
        std::size_t unused = 0;
        if (newton(V, Cn, o, {}, false, unused) == Outcome::converged) out.push_back(Cn);
      }
      if (k >= 2 && within_angle(Cc, C0, 0.75 * kTraceStep)) {
        closed = true;
        break;
      }
      s_prev = s;
      v = vn;
      C = Cc;
    }
  }
  return out;
}

}  // namespace

EquilibriumSet find_equilibria(const attsim::SimulatorParams<double>& p, const FinderOptions& options) {
  return find_equilibria(make_potential(p), options);
}

EquilibriumSet find_equilibria(const OrbitalPotential& V, const FinderOptions& o) {
  EquilibriumSet out;
  out.potential = V;
  if (!(V.scale > 0.0) || !std::isfinite(V.scale)) {
    // Nothing shapes V: every attitude is an equilibrium.
    DegenerateSet all;
    all.dimension = 3;
    out.degenerate.push_back(all);
    return out;
  }

  std::vector<Found> isolated;   // isolated critical points (singular Hessian or not)
  std::vector<Found> family;     // points on non-isolated families
  std::vector<int> family_dim;   // their family dimension
  std::vector<bool> followed;    // isolated[i]'s weak direction has been followed

  // Files a converged point: a duplicate, a new isolated point, or a point on a family.
  auto consider = [&](const Matrix3d& C) {
    for (auto* list : {&isolated, &family}) {
      for (Found& f : *list) {
        if (within_angle(C, f.C, o.duplicate_angle)) {
          ++f.hits;
          return;
        }
      }
    }
    Vector3d g;
    Matrix3d H;
    V.derivatives(C, g, H);
    const Solver es(H);
    const double lam_min = es.eigenvalues().cwiseAbs().minCoeff();
    Found f{C, 0.0, 1};
    if (lam_min > o.singular_tolerance * V.scale) {
      f.capture = std::min(1e-3, 0.1 * lam_min / V.scale);
      isolated.push_back(f);
      followed.push_back(false);
      return;
    }
    const std::vector<Vector3d> nulls = null_directions(V, C, o.singular_tolerance);
    if (!nulls.empty() && on_family(V, C, nulls)) {
      family.push_back(f);
      family_dim.push_back(static_cast<int>(nulls.size()));
    } else {
      isolated.push_back(f);  // an isolated point on a bifurcation: counted, stability undetermined
      followed.push_back(true);
    }
  };

  int round_starts = std::max(1, o.starts);
  bool first_round = true;
  for (;;) {
    const std::vector<Matrix3d> starts = spread_rotations(round_starts);
    out.starts += round_starts;
    for (const Matrix3d& start : starts) {
      Matrix3d C = start;
      std::size_t hit = 0;
      const Outcome r = newton(V, C, o, isolated, first_round, hit);
      if (r == Outcome::failed) continue;
      ++out.converged;
      if (r == Outcome::captured)
        ++isolated[hit].hits;
      else
        consider(C);
    }
    // Weak valleys: where one Hessian eigenvalue is much smaller than the others, critical points come
    // in close pairs along that direction (a family about to form) with small Newton basins; follow it.
    std::vector<Matrix3d> visited;
    for (std::size_t i = 0; i < isolated.size(); ++i) {
      if (followed[i]) continue;
      followed[i] = true;
      for (const Matrix3d& C : follow_weak_valley(V, isolated[i].C, o, visited)) consider(C);
      for (std::size_t j = 0; j < isolated.size(); ++j)
        for (const Matrix3d& c : visited)
          if (!followed[j] && within_angle(c, isolated[j].C, 0.5 * kTraceStep)) followed[j] = true;
    }
    // Morse check over the non-singular points.
    int sum = 0;
    for (const Found& f : isolated) {
      Vector3d g;
      Matrix3d H;
      V.derivatives(f.C, g, H);
      const Solver es(H);
      const Vector3d& lam = es.eigenvalues();
      if (lam.cwiseAbs().minCoeff() <= o.singular_tolerance * V.scale) continue;
      const int index = static_cast<int>((lam.array() < 0.0).count());
      sum += (index % 2 == 0) ? 1 : -1;
    }
    out.morse_alternating_sum = sum;
    out.morse_check_passed = family.empty() && sum == 0;
    if (!family.empty() || sum == 0 || round_starts * 2 > o.max_starts) break;
    round_starts *= 2;
    first_round = false;
  }

  // Report the isolated points.
  for (const Found& f : isolated) {
    Equilibrium e;
    e.C_OB = f.C;
    const attsim::Mat3<double> Cc = f.C;
    e.angles = attsim::angles_from_dcm<double>(Cc);
    e.potential = V.value(f.C);
    Vector3d g;
    Matrix3d H;
    V.derivatives(f.C, g, H);
    e.residual_torque = g.norm();
    const Solver es(H);
    e.hessian_eigenvalues = es.eigenvalues();
    e.hessian_singular = e.hessian_eigenvalues.cwiseAbs().minCoeff() <= o.singular_tolerance * V.scale;
    e.morse_index = static_cast<int>((e.hessian_eigenvalues.array() < 0.0).count());
    e.energy_minimum = !e.hessian_singular && e.hessian_eigenvalues(0) > 0.0;
    e.linear = analyse_linearisation(V, f.C, H, e.hessian_singular);
    out.equilibria.push_back(e);
  }
  std::sort(out.equilibria.begin(), out.equilibria.end(), [](const Equilibrium& a, const Equilibrium& b) {
    if (a.potential != b.potential) return a.potential < b.potential;
    for (int k = 0; k < 3; ++k)
      if (a.angles(k) != b.angles(k)) return a.angles(k) < b.angles(k);
    return false;
  });

  // Group the family points: trace one-dimensional families, lump higher-dimensional ones by dimension.
  std::vector<bool> assigned(family.size(), false);
  for (std::size_t i = 0; i < family.size(); ++i) {
    if (assigned[i]) continue;
    DegenerateSet set;
    set.C_OB = family[i].C;
    set.dimension = family_dim[i];
    assigned[i] = true;
    set.points_found = family[i].hits;
    if (set.dimension == 1) {
      bool closed = false;
      const std::vector<Matrix3d> curve = trace_family(V, family[i].C, o.singular_tolerance, closed);
      set.closed_curve = closed;
      for (std::size_t j = i + 1; j < family.size(); ++j) {
        if (assigned[j] || family_dim[j] != 1) continue;
        for (const Matrix3d& c : curve) {
          if (within_angle(c, family[j].C, 2.0 * kTraceStep)) {
            assigned[j] = true;
            set.points_found += family[j].hits;
            break;
          }
        }
      }
    } else {
      for (std::size_t j = i + 1; j < family.size(); ++j) {
        if (!assigned[j] && family_dim[j] == set.dimension) {
          assigned[j] = true;
          set.points_found += family[j].hits;
        }
      }
    }
    out.degenerate.push_back(set);
  }
  return out;
}

}  // namespace attsim::equilibria
