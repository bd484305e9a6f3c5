// attsim/math/quaternion.hpp — Hamilton quaternions, scalar first, and their direction cosines.
//
// Conventions: q = (w, x, y, z) = w + x i + y j + z k, Hamilton product (i j = k).
// q_OB rotates body components into orbital components: v_O = q_OB ⊗ v_B ⊗ q_OB*,
// and dcm_from_quaternion(q_OB) = C_OB with v_O = C_OB v_B (C_OB is the matrix a of docs/model.md §1).
#pragma once

#include <cmath>
#include <limits>

#include "attsim/core/types.hpp"

namespace attsim {

/// Hamilton product p ⊗ q.
template <typename T> inline Vec4<T> quaternion_multiply(const Vec4<T>& p, const Vec4<T>& q) noexcept {
  Vec4<T> r;
  r(0) = p(0) * q(0) - p(1) * q(1) - p(2) * q(2) - p(3) * q(3);
  r(1) = p(0) * q(1) + p(1) * q(0) + p(2) * q(3) - p(3) * q(2);
  r(2) = p(0) * q(2) - p(1) * q(3) + p(2) * q(0) + p(3) * q(1);
  r(3) = p(0) * q(3) + p(1) * q(2) - p(2) * q(1) + p(3) * q(0);
  return r;
}

/// Conjugate q* = (w, -x, -y, -z).
template <typename T> inline Vec4<T> quaternion_conjugate(const Vec4<T>& q) noexcept {
  return Vec4<T>(q(0), -q(1), -q(2), -q(3));
}

/// 1/|q| from n2 = |q|² > 0. Near 1, where a renormalised state always is after one RK4 step, it is the
/// first-order series (3 − n2)/2, whose error 3(n2 − 1)²/8 is below a quarter of an ulp of 1 for
/// |n2 − 1| ≤ 1024 ε (ε of the scalar type; float and double alike); elsewhere 1/sqrt(n2).
template <typename T> inline T inverse_norm(T n2) noexcept {
  constexpr double near_one = 1024.0 * static_cast<double>(std::numeric_limits<T>::epsilon());
  if (std::fabs(n2 - T(1)) <= T(near_one)) return T(1.5) - T(0.5) * n2;
  return T(1) / std::sqrt(n2);
}

/// Direction cosine matrix of a quaternion of any non-zero norm (the homogeneous form divides by |q|²,
/// so RK4 stage quaternions, which are not exactly unit, still give an orthogonal matrix to O(|q|²-1)).
template <typename T> inline Mat3<T> dcm_from_quaternion(const Vec4<T>& q) noexcept {
  const T w = q(0), x = q(1), y = q(2), z = q(3);
  // The ten products do not wait for the division, which then scales each entry once: the division,
  // the slowest operation on the path of every RK stage, runs while the entries are formed.
  // 19 multiplications, 15 additions, 1 division.
  const T ww = w * w, xx = x * x, yy = y * y, zz = z * z;
  const T xy = x * y, xz = x * z, yz = y * z;
  const T wx = w * x, wy = w * y, wz = w * z;
  const T s = T(2) / ((ww + xx) + (yy + zz));
  Mat3<T> c;
  c(0, 0) = T(1) - s * (yy + zz);
  c(0, 1) = s * (xy - wz);
  c(0, 2) = s * (xz + wy);
  c(1, 0) = s * (xy + wz);
  c(1, 1) = T(1) - s * (xx + zz);
  c(1, 2) = s * (yz - wx);
  c(2, 0) = s * (xz - wy);
  c(2, 1) = s * (yz + wx);
  c(2, 2) = T(1) - s * (xx + yy);
  return c;
}

/// Unit quaternion with non-negative scalar part from a proper orthogonal matrix (Shepperd's method:
/// the largest of the four squared components is extracted first, so no branch divides by a small number).
template <typename T> inline Vec4<T> quaternion_from_dcm(const Mat3<T>& c) noexcept {
  const T trace = c(0, 0) + c(1, 1) + c(2, 2);
  Vec4<T> q;
  if (trace >= c(0, 0) && trace >= c(1, 1) && trace >= c(2, 2)) {
    const T w4 = T(2) * std::sqrt(T(1) + trace);
    q << w4 / T(4), (c(2, 1) - c(1, 2)) / w4, (c(0, 2) - c(2, 0)) / w4, (c(1, 0) - c(0, 1)) / w4;
  } else if (c(0, 0) >= c(1, 1) && c(0, 0) >= c(2, 2)) {
    const T x4 = T(2) * std::sqrt(T(1) + c(0, 0) - c(1, 1) - c(2, 2));
    q << (c(2, 1) - c(1, 2)) / x4, x4 / T(4), (c(0, 1) + c(1, 0)) / x4, (c(0, 2) + c(2, 0)) / x4;
  } else if (c(1, 1) >= c(2, 2)) {
    const T y4 = T(2) * std::sqrt(T(1) + c(1, 1) - c(0, 0) - c(2, 2));
    q << (c(0, 2) - c(2, 0)) / y4, (c(0, 1) + c(1, 0)) / y4, y4 / T(4), (c(1, 2) + c(2, 1)) / y4;
  } else {
    const T z4 = T(2) * std::sqrt(T(1) + c(2, 2) - c(0, 0) - c(1, 1));
    q << (c(1, 0) - c(0, 1)) / z4, (c(0, 2) + c(2, 0)) / z4, (c(1, 2) + c(2, 1)) / z4, z4 / T(4);
  }
  if (q(0) < T(0)) q = -q;
  return q;
}

}  // namespace attsim
