// attsim/integrators/compensated_sum.hpp — adding a step's increment to the state without losing it.
//
// A fixed-step integrator adds an increment dx, about 1e-4 of the state at 10 Hz, to the state x at
// every step. Rounded into x, each addition loses up to half an ulp of x, i.e. a large fraction of the
// increment in float; over 10^5 steps that loss, not the method's truncation, is the float error.
// Compensated (Kahan) summation keeps what rounding drops: the state is carried as x + e, with e the
// error term of each component, and e is added back with the next increment:
//   y = dx + e;   s = x + y;   e = y − (s − x);   x = s.
// With |y| ≤ |x| (an increment is far smaller than its component, except near a zero crossing, where
// the absolute loss is tiny anyway), s − x is exact and e is exactly the rounding error of s
// (Møller 1965, Kahan 1965; Hairer, Lubich & Wanner, Geometric Numerical Integration, §VIII.5).
//
// Compiler contract (docs/integration.md): the four operations must be rounded as written. A compiler
// allowed to reassociate (-ffast-math, -fassociative-math) folds e to zero; the firmware headers refuse
// -ffast-math and -ffinite-math-only (core/fp_model.hpp), and tests/firmware/integrators/
// compensated_sum_test.cpp fails when the compensation is folded away. Contraction into fused
// multiply-adds cannot fold it: the four operations contain no product (a fused y = dx + e, with dx a
// product, is a more exact y, and the other three see y as one value).
#pragma once

#include "attsim/core/fp_model.hpp"

namespace attsim {

/// x + e ← x + e + dx for one component; e is the error term carried with x.
template <typename T> inline void compensated_add_component(T& x, T& e, T dx) noexcept {
  const T y = dx + e;
  const T s = x + y;
  e = y - (s - x);
  x = s;
}

/// x + e ← x + e + dx componentwise, for a vector of any fixed size; e is the error term carried with x.
/// A loop, not unrolled: on the M4F the unrolled form saves 29 instructions per step but costs flash,
/// and flash is the tighter budget there (docs/performance.md).
template <typename Vector> inline void compensated_add(Vector& x, Vector& e, const Vector& dx) noexcept {
  for (int i = 0; i < x.size(); ++i) compensated_add_component(x(i), e(i), dx(i));
}

}  // namespace attsim
