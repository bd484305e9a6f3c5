// attsim/math/angles.hpp — pitch α, yaw β, roll γ of docs/model.md §1 and their direction cosines.
//
// C_OB = R_Y(α) · R_Z(β) · R_X(γ) with active rotations about the orbital axes X (velocity),
// Y (orbit normal), Z (radial, outward). Angles in radians; the order in Vec3 is (α, β, γ).
// Ranges returned by angles_from_dcm: α, γ in [-π, π] (atan2's: −π where the sine's entry is −0), β in
// [-π/2, π/2].
// Gimbal lock: at |β| = π/2 (|a21| = 1) only α ± γ is defined; there γ = 0 is returned and α carries
// the whole rotation, so dcm_from_angles(angles_from_dcm(C)) == C still holds.
#pragma once

#include <cmath>

#include "attsim/core/types.hpp"

namespace attsim {

/// C_OB (the a_ij of docs/model.md §1) from (pitch α, yaw β, roll γ) [rad].
template <typename T> inline Mat3<T> dcm_from_angles(const Vec3<T>& angles) noexcept {
  const T sa = std::sin(angles(0)), ca = std::cos(angles(0));
  const T sb = std::sin(angles(1)), cb = std::cos(angles(1));
  const T sg = std::sin(angles(2)), cg = std::cos(angles(2));
  Mat3<T> a;
  a(0, 0) = ca * cb;
  a(0, 1) = sa * sg - ca * sb * cg;
  a(0, 2) = sa * cg + ca * sb * sg;
  a(1, 0) = sb;
  a(1, 1) = cb * cg;
  a(1, 2) = -cb * sg;
  a(2, 0) = -sa * cb;
  a(2, 1) = ca * sg + sa * sb * cg;
  a(2, 2) = ca * cg - sa * sb * sg;
  return a;
}

/// (pitch α, yaw β, roll γ) [rad] from C_OB; see the file comment for ranges and gimbal lock.
template <typename T> inline Vec3<T> angles_from_dcm(const Mat3<T>& a) noexcept {
  const T sb = a(1, 0) > T(1) ? T(1) : (a(1, 0) < T(-1) ? T(-1) : a(1, 0));
  const T cb = std::sqrt(a(0, 0) * a(0, 0) + a(2, 0) * a(2, 0));  // |cos β| from the first column
  const T beta = std::atan2(sb, cb);
  // Below this, atan2 of the cos β-scaled entries has lost most of its digits.
  const T lock = T(16) * Eigen::NumTraits<T>::epsilon();
  if (cb <= lock) {
    // a13 = sin(α + sinβ·γ), a33 = cos(α + sinβ·γ); with γ = 0 both give α.
    return Vec3<T>(std::atan2(a(0, 2), a(2, 2)), beta, T(0));
  }
  return Vec3<T>(std::atan2(-a(2, 0), a(0, 0)), beta, std::atan2(-a(1, 2), a(1, 1)));
}

}  // namespace attsim
