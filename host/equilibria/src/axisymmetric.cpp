// axisymmetric.cpp — paper 2's satellite at (m, n) and its case and stability condition.
#include "attsim/equilibria/axisymmetric.hpp"

#include <cmath>

namespace attsim::equilibria {

attsim::SimulatorParams<double> axisymmetric_satellite(double m, double n, double h_angle) {
  attsim::SimulatorParams<double> p;
  const double B = 0.03;
  const double A_minus_B = (n < 0.0 ? -0.01 : 0.01);
  p.inertia = attsim::Vec3<double>(B + A_minus_B, B, B);
  p.orbit.radius = attsim::Constants<double>::earth_radius + 500e3;
  p.orbit.inclination = 0.0;
  p.gravity_gradient.enabled = true;
  p.magnet.enabled = false;
  p.shell.enabled = false;
  p.aero.enabled = true;
  p.aero.force = 1e-6;
  const double w2 = p.orbit.rate() * p.orbit.rate();
  // n (A − B) = sqrt(h2² + h3²) ≥ 0 whatever the sign of A − B.
  const Eigen::Vector3d h = Eigen::Vector3d(m * A_minus_B, n * A_minus_B * std::cos(h_angle),
                                            n * A_minus_B * std::sin(h_angle));
  p.aero.r_cp_B = -h * w2 / p.aero.force;
  return p;
}

int axisymmetric_case(const Eigen::Matrix3d& C_OB, double tol) {
  const bool one = std::fabs(C_OB(1, 0)) <= tol, two = std::fabs(C_OB(2, 0)) <= tol;
  if (one && !two) return 1;
  if (two && !one) return 2;
  return 0;
}

bool paper_sufficient_condition(int case_id, double x, double m, double A_minus_B) {
  if (case_id == 1) return A_minus_B < 0.0 && x * (m + 3.0 * x * x * x) < 0.0 && 3.0 * x * x + m * x - 4.0 < 0.0;
  if (case_id == 2) return A_minus_B > 0.0 && x * (x * (4.0 * x * x - 1.0) + m) > 0.0 && x * (m - x * x * x) > 0.0;
  return false;
}

bool positive_definite_condition(int case_id, double x, double m, double A_minus_B) {
  if (case_id == 1) return A_minus_B < 0.0 && x * (3.0 * x + m) < 0.0;
  if (case_id == 2) return A_minus_B > 0.0 && x * (m - x) > 0.0;
  return false;
}

}  // namespace attsim::equilibria
