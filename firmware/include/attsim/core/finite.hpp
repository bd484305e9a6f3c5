// attsim/core/finite.hpp — finiteness checks, correct in builds without -ffast-math (which core/fp_model.hpp
// refuses).
#pragma once

#include <cmath>

#include "attsim/core/types.hpp"

namespace attsim {

/// True when x is neither NaN nor infinite.
template <typename T> inline bool is_finite(T x) noexcept { return std::isfinite(x); }

/// True when every coefficient of a fixed-size matrix is finite. Branch-free: x − x is +0 for a finite
/// x and NaN for ±inf or NaN, so the sum of those differences is zero exactly when all are finite (it
/// cannot overflow). One subtraction and one addition per coefficient and a single comparison, instead
/// of a classification and a branch per coefficient: this check runs on the state after every step.
template <typename T, int Rows, int Cols, int Options>
inline bool all_finite(const Eigen::Matrix<T, Rows, Cols, Options>& m) noexcept {
  static_assert(Rows > 0 && Cols > 0, "a fixed-size matrix");
  // NOLINTNEXTLINE(misc-redundant-expression): m − m is the finiteness test described above.
  const T zero_if_finite = (m - m).sum();  // fixed size: unrolled by Eigen
  return zero_if_finite == T(0);
}

}  // namespace attsim
