// so3.cpp — rotation-group tools of so3.hpp.
#include "attsim/equilibria/so3.hpp"

#include <algorithm>
#include <cmath>

#include "attsim/math/quaternion.hpp"

namespace attsim::equilibria {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v(2), v(1), v(2), 0.0, -v(0), -v(1), v(0), 0.0;
  return s;
}

Eigen::Matrix3d rotation_exp(const Eigen::Vector3d& phi) {
  const double theta2 = phi.squaredNorm();
  const double theta = std::sqrt(theta2);
  // sin θ / θ and (1 − cos θ) / θ², by their series below 1e-4 rad where the closed forms lose digits.
  double a = 1.0, b = 0.5;
  if (theta > 1e-4) {
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / theta2;
  } else {
    a = 1.0 - theta2 / 6.0;
    b = 0.5 - theta2 / 24.0;
  }
  const Eigen::Matrix3d K = skew(phi);
  return Eigen::Matrix3d::Identity() + a * K + b * K * K;
}

Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R) {
  const attsim::Mat3<double> Rc = R;
  const attsim::Vec4<double> q = attsim::quaternion_from_dcm<double>(Rc);  // q(0) >= 0: angle in [0, π]
  const Eigen::Vector3d v(q(1), q(2), q(3));
  const double s = v.norm();
  if (s == 0.0) return Eigen::Vector3d::Zero();
  const double theta = 2.0 * std::atan2(s, q(0));
  return (theta / s) * v;
}

double rotation_distance(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  const double x = (A - B).norm() / (2.0 * std::sqrt(2.0));
  return 2.0 * std::asin(std::min(1.0, x));
}

bool within_angle(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B, double theta) {
  const double r = 2.0 * std::sqrt(2.0) * std::sin(0.5 * theta);  // |A − B|_F at angle theta
  return (A - B).squaredNorm() < r * r;
}

Eigen::Matrix3d reorthonormalize(const Eigen::Matrix3d& C) {
  const attsim::Mat3<double> Cc = C;
  attsim::Vec4<double> q = attsim::quaternion_from_dcm<double>(Cc);
  q /= q.norm();
  return attsim::dcm_from_quaternion<double>(q);
}

std::vector<Eigen::Matrix3d> spread_rotations(int n) {
  std::vector<Eigen::Matrix3d> out;
  if (n <= 0) return out;
  out.reserve(static_cast<std::size_t>(n));
  // φ = √2 and ψ, the real root of ψ⁴ = ψ + 4: two irrational steps for the two angles of the spiral.
  const double phi = std::sqrt(2.0);
  const double psi = 1.533751168755204288118041;
  const double two_pi = 2.0 * M_PI;
  for (int i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) + 0.5;
    const double t = s / static_cast<double>(n);
    const double r = std::sqrt(t), R = std::sqrt(1.0 - t);
    const double alpha = two_pi * s / phi, beta = two_pi * s / psi;
    attsim::Vec4<double> q(r * std::sin(alpha), r * std::cos(alpha), R * std::sin(beta), R * std::cos(beta));
    out.push_back(attsim::dcm_from_quaternion<double>(q));
  }
  return out;
}

}  // namespace attsim::equilibria
