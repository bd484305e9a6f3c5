// attsim/core/finite.hpp — finiteness checks that stay correct under -ffast-math-free builds.
#pragma once

#include <cmath>

#include "attsim/core/types.hpp"

namespace attsim {

/// True when x is neither NaN nor infinite.
template <typename T> inline bool is_finite(T x) noexcept { return std::isfinite(x); }

/// True when every coefficient of a fixed-size matrix is finite.
template <typename Derived> inline bool all_finite(const Eigen::MatrixBase<Derived>& m) noexcept {
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    if (!std::isfinite(m.coeff(i))) return false;
  }
  return true;
}

}  // namespace attsim
