// attsim/core/finite.hpp — finiteness checks that stay correct under -ffast-math-free builds.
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
template <typename Derived> inline bool all_finite(const Eigen::MatrixBase<Derived>& m) noexcept {
  using Scalar = typename Derived::Scalar;
  // NOLINTNEXTLINE(misc-redundant-expression): m − m is the finiteness test described above.
  const Scalar zero_if_finite = (m - m).sum();  // fixed size: unrolled by Eigen
  return zero_if_finite == Scalar(0);
}

}  // namespace attsim
