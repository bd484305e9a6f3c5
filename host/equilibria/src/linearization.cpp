// linearization.cpp — the gyroscopic linearisation of linearization.hpp and its eigenvalues.
#include "attsim/equilibria/linearization.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "attsim/equilibria/so3.hpp"

namespace attsim::equilibria {

const char* to_string(LinearStability s) {
  switch (s) {
    case LinearStability::stable: return "stable";
    case LinearStability::unstable: return "unstable";
    case LinearStability::undetermined: return "undetermined";
  }
  return "undetermined";
}

Matrix6d linearised_matrix(const OrbitalPotential& V, const Eigen::Matrix3d& C0, const Eigen::Matrix3d& H) {
  const Eigen::Matrix3d J = V.inertia.asDiagonal();
  const Eigen::Vector3d Y = C0.row(1).transpose();
  const Eigen::Matrix3d G = V.omega0 * (J * skew(Y) - skew(J * Y) + skew(Y) * J);
  const Eigen::Matrix3d Jinv = V.inertia.cwiseInverse().asDiagonal();
  Matrix6d A = Matrix6d::Zero();
  A.block<3, 3>(0, 3) = Eigen::Matrix3d::Identity();
  A.block<3, 3>(3, 0) = -Jinv * H;
  A.block<3, 3>(3, 3) = -Jinv * G;
  return A;
}

std::array<std::complex<double>, 6> sorted_eigenvalues(const Matrix6d& A) {
  Eigen::EigenSolver<Matrix6d> es(A, false);
  std::array<std::complex<double>, 6> l;
  for (int i = 0; i < 6; ++i) l[static_cast<std::size_t>(i)] = es.eigenvalues()(i);
  std::sort(l.begin(), l.end(), [](const auto& a, const auto& b) {
    if (a.real() != b.real()) return a.real() > b.real();
    return a.imag() > b.imag();
  });
  return l;
}

LinearAnalysis analyse_linearisation(const OrbitalPotential& V, const Eigen::Matrix3d& C0, const Eigen::Matrix3d& H,
                                     bool hessian_singular) {
  LinearAnalysis out;
  out.eigenvalues = sorted_eigenvalues(linearised_matrix(V, C0, H));
  out.max_real_part = out.eigenvalues[0].real();
  for (const auto& l : out.eigenvalues) out.spectral_radius = std::max(out.spectral_radius, std::abs(l));
  if (hessian_singular)
    out.stability = LinearStability::undetermined;
  else if (out.max_real_part > kImaginaryAxisTolerance * out.spectral_radius)
    out.stability = LinearStability::unstable;
  else
    out.stability = LinearStability::stable;
  return out;
}

}  // namespace attsim::equilibria
