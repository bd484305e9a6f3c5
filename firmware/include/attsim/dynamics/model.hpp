// attsim/dynamics/model.hpp — what a model of the set is, and the traits the set reads off it.
//
// A model is a plain struct (no base class, no virtual function); the set (dynamics/model_set.hpp)
// resolves every call at compile time. Every model has:
//   bool enabled;                                  include it in the sum (each model is switchable)
//   static constexpr bool magnetic;                reads c.B_B or c.dB_B_dt (the field is then formed)
//   static constexpr bool conservative;            derives from a potential: it then also has
//                                                  T potential(const TorqueContext<T>&) const noexcept [J]
//   Status validate() const noexcept;              its own parameter checks
// and, if it owns no state (state_size 0, the default),
//   Vec3<T> torque(const TorqueContext<T>& c) const noexcept;                               [N m]
// or, if it owns `static constexpr int state_size = N` (N > 0) variables integrated with the attitude,
//   Vec3<T> torque(const TorqueContext<T>& c, const T* s, T* ds_dt) const noexcept;
//       the torque [N m] at its state s[0..N) and, into ds_dt[0..N), the state's time derivative;
//   void initial_state(const TorqueContext<T>& c, T* s) const noexcept;
//       its state at init, from the initial context (rates and field rate filled);
//   std::uint32_t constrain(T* s) const noexcept;
//       after each step: brings s back into its domain; bit i set when variable i was held (N <= 32).
// Optional: `static constexpr bool needs_rates = true` when the model reads c.omega_BN_B, c.omega_BO_B or
// c.dB_B_dt: its torque() and initial_state() then take a `const RateContext<T>&` (the rates are formed
// only when such a model is on); `void prepare() noexcept`, called
// once by Simulator::init after validate() succeeded (coefficients derived from the parameters). A
// model's default-constructed value is its disabled, valid state.
#pragma once

#include <type_traits>
#include <utility>

#include "attsim/core/types.hpp"

namespace attsim {

namespace detail {
template <typename M, typename = void> struct StateSizeOf : std::integral_constant<int, 0> {};
template <typename M>
struct StateSizeOf<M, std::void_t<decltype(M::state_size)>> : std::integral_constant<int, M::state_size> {};
template <typename M, typename = void> struct NeedsRatesOf : std::false_type {};
template <typename M>
struct NeedsRatesOf<M, std::void_t<decltype(M::needs_rates)>> : std::integral_constant<bool, M::needs_rates> {};
template <typename M, typename = void> struct HasPrepare : std::false_type {};
template <typename M> struct HasPrepare<M, std::void_t<decltype(std::declval<M&>().prepare())>> : std::true_type {};
}  // namespace detail

/// True when model M derives coefficients in prepare().
template <typename M> inline constexpr bool model_has_prepare = detail::HasPrepare<M>::value;

/// Number of state variables model M integrates (0 when it declares none).
template <typename M> inline constexpr int model_state_size = detail::StateSizeOf<M>::value;

/// True when model M reads the stage's rates or the field's rate.
template <typename M> inline constexpr bool model_needs_rates = detail::NeedsRatesOf<M>::value;

/// State vector of the attitude (q_OB, omega_BN_B: entries 0..6) followed by `extra` model variables.
template <typename T, int extra> using ExtendedState = Eigen::Matrix<T, 7 + extra, 1, Eigen::DontAlign>;

}  // namespace attsim
