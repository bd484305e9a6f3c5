// attsim/integrators/compensated_unit_norm.hpp — bringing a compensated quaternion back to unit norm
// without rounding it again.
//
// The simulator carries the quaternion as q + e, e the error term of the compensated update
// (integrators/compensated_sum.hpp). Scaling q by 1/|q| would round every component again, half an ulp,
// which is what the compensation removed. Instead the deviation δ = |q + e|² − 1 is formed to far below
// the scalar's resolution, in the scalar itself, and the first-order correction −(δ/2) q goes into the
// error term, from where the next compensated update adds it: |(q + e)(1 − δ/2)|² = 1 + O(δ²).
//   q_i² = p_i + r_i exactly: p_i the rounded product, r_i = fma(q_i, q_i, −p_i);
//   Σ p_i = s + c exactly, by TwoSum (Knuth, TAOCP vol. 2, §4.2.2); s − 1 exactly (Sterbenz's lemma:
//   s is in [1/2, 2]);
//   δ = (s − 1) + (c + Σ r_i + 2 Σ q_i e_i), every term after the first a few ulps at most, so their
//   rounding is a few ulps of an ulp; Σ e_i² (an ulp squared) is left out.
// Valid for | |q|² − 1 | <= 1/4 (s in [1/2, 2]); the simulator calls it within 2^-10.
// Compiler contract (core/fp_model.hpp, docs/integration.md): sums rounded as written, no reassociation.
// The firmware allows contraction into fused multiply-adds (-ffp-contract=fast), which may fuse a product
// q_i² into a sum that must see it rounded; so p_i is formed as fma(q_i, q_i, 0), the rounded product as
// a value no compiler fuses further (folding it to q_i · q_i could change the sign of a zero result,
// which IEEE semantics forbid). tests/firmware/integrators/compensated_unit_norm_test.cpp fails when an
// exact term is lost; it passes built for the host with -march=haswell -ffp-contract=fast as well.
#pragma once

#include <cmath>

#include "attsim/core/fp_model.hpp"

namespace attsim {

namespace detail {
/// a + b = s + err exactly, s the rounded sum (TwoSum: no condition on the magnitudes).
template <typename T> inline T two_sum(T a, T b, T& err) noexcept {
  const T s = a + b;
  const T b_virtual = s - a;
  err = (a - (s - b_virtual)) + (b - b_virtual);
  return s;
}
}  // namespace detail

/// |q + e|² − 1 [-] for the 4 components q[0..3] and their error terms e[0..3], accurate to a few ulps
/// of the scalar's ulp (| |q|² − 1 | <= 1/4).
template <typename T> inline T unit_norm_deviation(const T* q, const T* e) noexcept {
  const T p0 = std::fma(q[0], q[0], T(0)), p1 = std::fma(q[1], q[1], T(0));
  const T p2 = std::fma(q[2], q[2], T(0)), p3 = std::fma(q[3], q[3], T(0));
  const T r = (std::fma(q[0], q[0], -p0) + std::fma(q[1], q[1], -p1)) +
              (std::fma(q[2], q[2], -p2) + std::fma(q[3], q[3], -p3));
  const T qe = (q[0] * e[0] + q[1] * e[1]) + (q[2] * e[2] + q[3] * e[3]);
  T c1, c2, c3;
  const T s = detail::two_sum(detail::two_sum(detail::two_sum(p0, p1, c1), p2, c2), p3, c3);
  return (s - T(1)) + (((c1 + c2) + c3) + r + T(2) * qe);
}

/// e ← e − (δ/2) q with δ = unit_norm_deviation(q, e): q + e of unit norm to second order in δ, q itself
/// untouched (the next compensated update moves the correction into it).
template <typename T> inline void compensated_unit_norm(const T* q, T* e) noexcept {
  const T half_deviation = T(0.5) * unit_norm_deviation(q, e);
  for (int i = 0; i < 4; ++i) e[i] -= half_deviation * q[i];
}

}  // namespace attsim
