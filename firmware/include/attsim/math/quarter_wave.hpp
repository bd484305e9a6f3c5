// attsim/math/quarter_wave.hpp — sin w and cos w for |w| <= π/2, by their Taylor series.
//
// For the right-hand side of models that need a sine and a cosine of a bounded angle at every RK stage
// (torques/hysteresis_rods.hpp): no argument reduction, no branch, no library call. Sums of powers of
// w² with the coefficients (−1)^k/(2k+1)! (sin w / w) and (−1)^k/(2k)! (cos w). The series are cut where
// the first omitted term is below the scalar's resolution at |w| = π/2: for a 4-byte scalar after w¹³
// (sin; first omitted term (π/2)^15/15! = 6.8e-10) and w¹² (cos; 6.4e-9); otherwise after w²¹ (1.3e-18)
// and w²⁰ (1.9e-17).
#pragma once

#include <utility>

#include "attsim/core/inline.hpp"

namespace attsim {

namespace detail {
// (−1)^k/(2k+1)! and (−1)^k/(2k)!, k = 0..10, as constants of the scalar type (from their doubles).
template <typename T> inline constexpr T sin_series[] = {T(1.0), T(-0.16666666666666666), T(0.008333333333333333), T(-0.0001984126984126984), T(2.7557319223985893e-06), T(-2.505210838544172e-08), T(1.6059043836821613e-10), T(-7.647163731819816e-13), T(2.8114572543455206e-15), T(-8.22063524662433e-18), T(1.9572941063391263e-20)};
template <typename T> inline constexpr T cos_series[] = {T(1.0), T(-0.5), T(0.041666666666666664), T(-0.001388888888888889), T(2.48015873015873e-05), T(-2.755731922398589e-07), T(2.08767569878681e-09), T(-1.1470745597729725e-11), T(4.779477332387385e-14), T(-1.5619206968586225e-16), T(4.110317623312165e-19)};
}  // namespace detail

namespace detail {
// Σ_k series[k] x2^k for k = 0..terms−1 (K = 1..terms−1 in the pack), both series over the same powers:
// the powers of x2 are formed once, each from two lower ones (a short dependency chain), and every term
// is one fused multiply-add into its sum.
template <typename T, int... K>
ATTSIM_ALWAYS_INLINE void sin_cos_series(T x2, T& s, T& c, std::integer_sequence<int, 0, K...>) noexcept {
  T p[sizeof...(K) + 1];
  p[0] = T(1);
  ((p[K] = K == 1 ? x2 : p[K / 2] * p[K - K / 2]), ...);
  s = sin_series<T>[0];
  c = cos_series<T>[0];
  ((s += sin_series<T>[K] * p[K], c += cos_series<T>[K] * p[K]), ...);
}
}  // namespace detail

/// sin w and cos w [-] for |w| <= π/2 [rad] (outside that range the truncation error grows).
template <typename T> ATTSIM_ALWAYS_INLINE void sin_cos_quarter_wave(T w, T& sin_w, T& cos_w) noexcept {
  constexpr int terms = sizeof(T) <= 4 ? 7 : 11;  // coefficients of each series
  T s, c;
  detail::sin_cos_series(w * w, s, c, std::make_integer_sequence<int, terms>{});
  sin_w = s * w;
  cos_w = c;
}

}  // namespace attsim
