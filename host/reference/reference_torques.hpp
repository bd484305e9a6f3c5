// reference_torques.hpp — the torques of docs/model.md §4 written out from the papers' component formulas.
//
// Written independently of firmware/ (which the reference must not call), on the direction cosines
// a_ij = cos(body axis j, orbital axis i): row i of `a` is orbital axis i (X along the velocity, Y along
// the orbit normal, Z radial outward) in body components, so X̂_B = (a11, a12, a13) and so on.
// Indices below are zero-based: a[0][2] is a13. Torques in body axes [N m], scalar Real.
#pragma once

#include <array>
#include <cstddef>

namespace attsim::host::reference {

template <typename Real> using Mat = std::array<std::array<Real, 3>, 3>;  //!< 3×3, row-major
template <typename Real> using Dcm = Mat<Real>;                            //!< a_ij, row = orbital axis
template <typename Real> using Vec = std::array<Real, 3>;                 //!< body-axis components

/// Gravity gradient (both papers): 3ω0² ((C−B) a32 a33, (A−C) a33 a31, (B−A) a31 a32).
template <typename Real> Vec<Real> gravity_gradient_torque(const Dcm<Real>& a, const Vec<Real>& J, Real omega0) {
  const Real k = Real(3) * omega0 * omega0;
  return {k * (J[2] - J[1]) * a[2][1] * a[2][2], k * (J[0] - J[2]) * a[2][2] * a[2][0],
          k * (J[1] - J[0]) * a[2][0] * a[2][1]};
}

/// Drag Q along −X at the centre of pressure r = (a, b, c) (paper 2, with h = −Q r / ω0²):
/// ω0² (h2 a13 − h3 a12, h3 a11 − h1 a13, h1 a12 − h2 a11).
template <typename Real> Vec<Real> aerodynamic_torque(const Dcm<Real>& a, Real Q, const Vec<Real>& r) {
  const Real h1 = -Q * r[0], h2 = -Q * r[1], h3 = -Q * r[2];  // ω0² h_i
  return {h2 * a[0][2] - h3 * a[0][1], h3 * a[0][0] - h1 * a[0][2], h1 * a[0][1] - h2 * a[0][0]};
}

/// Body components of a vector given in orbital components: v_B,j = Σ_i a_ij v_O,i.
template <typename Real> Vec<Real> to_body(const Dcm<Real>& a, const Vec<Real>& v_O) {
  Vec<Real> v{};
  for (std::size_t j = 0; j < 3; ++j) v[j] = a[0][j] * v_O[0] + a[1][j] * v_O[1] + a[2][j] * v_O[2];
  return v;
}

/// Permanent dipole m in the field B (body axes): m × B = (m2 B3 − m3 B2, m3 B1 − m1 B3, m1 B2 − m2 B1).
template <typename Real> Vec<Real> dipole_torque(const Vec<Real>& m, const Vec<Real>& B) {
  return {m[1] * B[2] - m[2] * B[1], m[2] * B[0] - m[0] * B[2], m[0] * B[1] - m[1] * B[0]};
}

/// Induced magnetization m_ind = K B (K symmetric, body axes): torque m_ind × B (paper 1's shell is
/// K = k ê êᵀ, giving ζ(−γ23 γ33, γ13 γ33, 0) for ê = z).
template <typename Real> Vec<Real> induced_torque(const Mat<Real>& K, const Vec<Real>& B) {
  Vec<Real> m{};
  for (std::size_t i = 0; i < 3; ++i) m[i] = K[i][0] * B[0] + K[i][1] * B[1] + K[i][2] * B[2];
  return dipole_torque<Real>(m, B);
}

}  // namespace attsim::host::reference
