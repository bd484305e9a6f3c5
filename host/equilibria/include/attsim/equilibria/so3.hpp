// attsim/equilibria/so3.hpp — the few rotation-group tools the equilibrium finder needs.
//
// Conventions: rotations are direction cosine matrices C_OB (v_O = C_OB v_B, the a_ij of docs/model.md §1).
// A perturbation φ [rad] is a rotation of the body in its own axes: C_OB → C_OB · exp(φ^),
// with φ^ the skew matrix of φ (φ^ v = φ × v).
#pragma once

#include <vector>

#include <Eigen/Core>

namespace attsim::equilibria {

/// The skew (cross-product) matrix v^ with v^ w = v × w.
Eigen::Matrix3d skew(const Eigen::Vector3d& v);

/// exp(φ^): the rotation by |φ| [rad] about φ/|φ| (Rodrigues' formula, exact for small φ too).
Eigen::Matrix3d rotation_exp(const Eigen::Vector3d& phi);

/// The rotation vector φ [rad] with exp(φ^) = R, |φ| ≤ π (R proper orthogonal).
Eigen::Vector3d rotation_log(const Eigen::Matrix3d& R);

/// Angle [rad] of the rotation Aᵀ B, accurate for small angles (from |A − B|_F = 2√2 sin(θ/2)).
double rotation_distance(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B);

/// True when the rotation Aᵀ B is by less than theta [rad] (0 ≤ theta ≤ π); cheaper than rotation_distance.
bool within_angle(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B, double theta);

/// The proper orthogonal matrix nearest a nearly orthogonal C (via its unit quaternion).
Eigen::Matrix3d reorthonormalize(const Eigen::Matrix3d& C);

/// n rotations spread evenly over SO(3), deterministic: the super-Fibonacci spiral of unit quaternions
/// (M. Alexa, "Super-Fibonacci Spirals", CVPR 2022), returned as direction cosine matrices.
std::vector<Eigen::Matrix3d> spread_rotations(int n);

}  // namespace attsim::equilibria
