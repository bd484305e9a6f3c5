// attsim/math/quarter_wave.hpp — sin w and cos w for |w| <= π/2, by polynomials in w².
//
// For the right-hand side of models that need a sine and a cosine of a bounded angle at every RK stage
// (torques/hysteresis_rods.hpp): no argument reduction, no branch, no library call. With z = w²,
// sin w = w S(z) and cos w = C(z), S and C the Chebyshev interpolants of sin(√z)/√z and cos(√z) on
// [0, (π/2)²] (firmware/tools/quarter_wave_coefficients.py), with as many terms as the scalar's
// resolution needs: for a 4-byte scalar 5 each, otherwise 9. With the coefficients as stored (rounded to
// the scalar) and exact arithmetic, |sin w/w − S| and |cos w − C| are about 1e-8 and 6e-8 in float (ε/2 =
// 6e-8), 2e-17 and 1e-16 in double (ε/2 = 1.1e-16); the evaluation's rounding adds a few ε (the test holds
// the result within 4 ε of the C library).
#pragma once

#include <utility>

#include "attsim/core/inline.hpp"

namespace attsim {

namespace detail {
// Coefficients of S and C, lowest power first (quarter_wave_coefficients.py), as constants of the scalar
// type (from their doubles): for a 4-byte scalar, and for the others.
template <typename T> inline constexpr T sin_coefficients_4[] = {T(0.999999995698809), T(-0.16666657947846011), T(0.008333050170671773), T(-0.00019809017408678003), T(2.605107635334788e-06)};
template <typename T> inline constexpr T cos_coefficients_4[] = {T(0.9999999530275123), T(-0.49999904777792115), T(0.04166357316018825), T(-0.001385362953617557), T(2.3152416659997792e-05)};
template <typename T> inline constexpr T sin_coefficients_8[] = {T(1.0), T(-0.16666666666666666), T(0.008333333333333186), T(-0.00019841269841208676), T(2.7557319211229606e-06), T(-2.505210689056952e-08), T(1.605894087848656e-10), T(-7.643026557971632e-13), T(2.7215749422983443e-15)};
template <typename T> inline constexpr T cos_coefficients_8[] = {T(1.0), T(-0.4999999999999997), T(0.04166666666666388), T(-0.001388888888877299), T(2.4801587277414926e-05), T(-2.755731639102575e-07), T(2.0876561839933163e-09), T(-1.1462901901757276e-11), T(4.608977003001797e-14)};

// S(z) and C(z) over the same powers of z (K = 1..terms−1 in the pack): the powers are formed once,
// each from two lower ones (a short dependency chain), and every term is one fused multiply-add.
template <typename T, int... K>
ATTSIM_ALWAYS_INLINE void sin_cos_series(T z, const T* S, const T* C, T& s, T& c,
                                         std::integer_sequence<int, 0, K...>) noexcept {
  T p[sizeof...(K) + 1];
  p[0] = T(1);
  ((p[K] = K == 1 ? z : p[K / 2] * p[K - K / 2]), ...);
  s = S[0];
  c = C[0];
  ((s += S[K] * p[K], c += C[K] * p[K]), ...);
}
}  // namespace detail

/// sin w and cos w [-] for |w| <= π/2 [rad] (outside that range the error grows).
template <typename T> ATTSIM_ALWAYS_INLINE void sin_cos_quarter_wave(T w, T& sin_w, T& cos_w) noexcept {
  constexpr bool four_bytes = sizeof(T) <= 4;
  constexpr int terms = four_bytes ? 5 : 9;  // coefficients of each polynomial
  constexpr const T* S = four_bytes ? detail::sin_coefficients_4<T> : detail::sin_coefficients_8<T>;
  constexpr const T* C = four_bytes ? detail::cos_coefficients_4<T> : detail::cos_coefficients_8<T>;
  T s, c;
  detail::sin_cos_series(w * w, S, C, s, c, std::make_integer_sequence<int, terms>{});
  sin_w = s * w;
  cos_w = c;
}

}  // namespace attsim
