// attsim/equilibria/axisymmetric.hpp — paper 2's axisymmetric satellite with drag, in its own parameters.
//
// Sarychev–Gutnik (docs/model.md §6): A ≠ B = C (symmetry axis body x), drag at the centre of pressure
// r_cp = (a, b, c), h = −Q r_cp / ω0², and the two dimensionless parameters
//   m = h1 / (A − B),   n = sqrt(h2² + h3²) / (A − B)     (n carries the sign of A − B).
// Every equilibrium has a21 = 0 (case 1) or a31 = 0 (case 2); the sufficient stability conditions printed are
//   case 1: A − B < 0,  a11 (m + 3 a11³) < 0,  3 a11² + m a11 − 4 < 0              (paper 2, eq. 27)
//   case 2: A − B > 0,  a11 [a11 (4 a11² − 1) + m] > 0,  a11 (m − a11³) > 0        (paper 2, eq. 30)
// Re-derived from the paper's own coefficients (26), (29): the second variation also needs the determinant
// of its coupled 2×2 block positive, A_ββ A_γγ − A_βγ² = −4 (A−B)² (3a11 + m)(1 − a11²)/a11 in case 1 and
// A_αα A_γγ − A_αγ² = 4 (A−B)² (m − a11)(1 − a11²) a11 in case 2, which the printed conditions replace by the
// sign of A − B. With it, and |a11| < 1, positive definiteness reduces to
//   case 1: A − B < 0 and a11 (3 a11 + m) < 0;     case 2: A − B > 0 and a11 (m − a11) > 0,
// which imply the printed inequalities (docs/equilibria.md shows an equilibrium meeting (27) that is unstable).
#pragma once

#include <Eigen/Core>

#include "attsim/sim/simulator_params.hpp"

namespace attsim::equilibria {

/// The satellite used for paper 2's figures at (m, n): a 500 km equatorial orbit, B = C = 0.03 kg m²,
/// A = B + 0.01 sign(n) (A > B at n = 0), gravity gradient and a 1 µN drag; the centre of pressure
/// gives h = (A − B)(m, n cos θ, n sin θ), θ = h_angle [rad] (only h2² + h3² matters for B = C).
attsim::SimulatorParams<double> axisymmetric_satellite(double m, double n, double h_angle = 0.5);

/// Paper 2's case of an equilibrium: 1 when |a21| ≤ tol, 2 when |a31| ≤ tol, 0 otherwise (or both).
int axisymmetric_case(const Eigen::Matrix3d& C_OB, double tol = 1e-7);

/// Paper 2's sufficient stability condition as printed: (27) for case 1, (30) for case 2, at x = a11, m, A − B.
bool paper_sufficient_condition(int case_id, double x, double m, double A_minus_B);

/// The re-derived condition for a positive definite second variation (see the file comment), at x = a11.
bool positive_definite_condition(int case_id, double x, double m, double A_minus_B);

}  // namespace attsim::equilibria
