// attsim/equilibria/axisymmetric.hpp — paper 2's axisymmetric satellite with drag, in its own parameters.
//
// Sarychev–Gutnik (MODEL.md §6): A ≠ B = C (symmetry axis body x), drag at the centre of pressure
// r_cp = (a, b, c), h = −Q r_cp / ω0², and the two dimensionless parameters
//   m = h1 / (A − B),   n = sqrt(h2² + h3²) / (A − B)     (n carries the sign of A − B).
// Every equilibrium has a21 = 0 (case 1) or a31 = 0 (case 2); the sufficient stability conditions are
//   case 1: A − B < 0,  a11 (m + 3 a11³) < 0,  3 a11² + m a11 − 4 < 0              (paper 2, eq. 27)
//   case 2: A − B > 0,  a11 [a11 (4 a11² − 1) + m] > 0,  a11 (m − a11³) > 0        (paper 2, eq. 30)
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

/// Paper 2's sufficient stability condition (27) for case 1 or (30) for case 2 at a11, m and sign(A − B).
bool sufficient_condition(int case_id, double a11, double m, double A_minus_B);

}  // namespace attsim::equilibria
