// attsim/dynamics/model_set.hpp — a compile-time set of models (dynamics/model.hpp), summed by a fold.
//
// The set is a tuple; every call below is resolved at compile time (no base class, no function pointer,
// no lookup by name). The models' own state variables are laid out one model after the other, in tuple
// order, after the attitude's seven (ExtendedState): model I owns entries [7 + state_offset<I>,
// 7 + state_offset<I> + model_state_size<M_I>). A disabled model's state is held constant.
#pragma once

#include <cstddef>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <utility>

#include "attsim/core/inline.hpp"
#include "attsim/core/status.hpp"
#include "attsim/dynamics/model.hpp"
#include "attsim/dynamics/torque_context.hpp"

namespace attsim {

template <typename T, typename... Models> struct ModelSet {
  using Scalar = T;                      //!< scalar of every model
  using Tuple = std::tuple<Models...>;   //!< the models' types, in order
  static constexpr std::size_t size = sizeof...(Models);                          //!< number of models
  static constexpr int state_size = (0 + ... + model_state_size<Models>);         //!< their state variables
  static constexpr bool may_need_rates = (false || ... || model_needs_rates<Models>);  //!< rates ever formed
  static_assert(state_size <= 32, "a set holds at most 32 state variables (one bit each in held masks)");

  Tuple models;  //!< the models, each with its own parameters and `enabled` flag

  /// First index of model type M in the set; size when M is not in it.
  template <typename M> static constexpr std::size_t index_of() noexcept {
    constexpr bool match[] = {std::is_same_v<M, Models>..., false};
    std::size_t i = 0;
    while (i < size && !match[i]) ++i;
    return i;
  }
  /// True when model type M is in the set.
  template <typename M> static constexpr bool contains() noexcept { return index_of<M>() < size; }

  /// Offset of model I's state within the models' variables.
  template <std::size_t I> static constexpr int state_offset() noexcept {
    constexpr int sizes[] = {model_state_size<Models>..., 0};
    int o = 0;
    for (std::size_t k = 0; k < I; ++k) o += sizes[k];
    return o;
  }

  /// The model of type M.
  template <typename M> const M& get() const noexcept { return std::get<index_of<M>()>(models); }
  template <typename M> M& get() noexcept { return std::get<index_of<M>()>(models); }

  /// Sum of the enabled torques [N m], in tuple order, at models' state s; writes the state's derivative
  /// into ds (zero for a disabled model). s and ds hold state_size entries (unused when it is 0). Always
  /// inlined into the right-hand side (its one caller) and accumulated in three scalars, which stay in
  /// registers (a Vec3 accumulator is spilled to memory and re-read with partial vector loads).
  template <typename C> ATTSIM_ALWAYS_INLINE Vec3<T> total(const C& c, const T* s, T* ds) const noexcept {
    T s0 = T(0), s1 = T(0), s2 = T(0);
    sum_each(c, s, ds, s0, s1, s2, std::index_sequence_for<Models...>{});
    return Vec3<T>(s0, s1, s2);
  }

  /// Each model's torque [N m] at the models' state s, in tuple order; zero for a disabled model.
  template <typename C> void contributions(const C& c, const T* s, Vec3<T> (&out)[size]) const noexcept {
    each_indexed(c, s, out, std::index_sequence_for<Models...>{});
  }

  /// Sum of the enabled conservative models' potentials [J] (their terms of the Jacobi integral).
  T potential(const TorqueContext<T>& c) const noexcept {
    T sum = T(0);
    const auto term = [&](const auto& m) {
      if constexpr (std::decay_t<decltype(m)>::conservative) {
        if (m.enabled) sum += m.potential(c);
      }
    };
    std::apply([&](const auto&... m) { (term(m), ...); }, models);
    return sum;
  }

  /// True when every enabled model derives from a potential.
  bool all_enabled_conservative() const noexcept {
    return std::apply([](const auto&... m) { return ((!m.enabled || m.conservative) && ... && true); }, models);
  }

  /// True when an enabled model depends on the geomagnetic field.
  bool any_magnetic_enabled() const noexcept {
    return std::apply([](const auto&... m) { return ((m.enabled && m.magnetic) || ... || false); }, models);
  }

  /// True when an enabled model reads the rates or the field's rate.
  bool any_rates_enabled() const noexcept {
    return std::apply(
        [](const auto&... m) { return ((m.enabled && model_needs_rates<std::decay_t<decltype(m)>>) || ... || false); },
        models);
  }

  /// First non-ok status of the models' own validation, in tuple order.
  Status validate() const noexcept {
    Status st = Status::ok;
    std::apply([&](const auto&... m) { ((st = (st == Status::ok ? m.validate() : st)), ...); }, models);
    return st;
  }

  /// Lets every model derive its coefficients from its parameters (after validate() succeeded).
  void prepare() noexcept {
    std::apply(
        [](auto&... m) {
          const auto one = [](auto& model) {
            if constexpr (model_has_prepare<std::decay_t<decltype(model)>>) model.prepare();
          };
          (one(m), ...);
        },
        models);
  }

  /// The models' initial state into s (state_size entries) from the initial context; zero for a
  /// disabled model.
  template <typename C> void initial_state(const C& c, T* s) const noexcept {
    init_each(c, s, std::index_sequence_for<Models...>{});
  }

  /// Brings every enabled model's state back into its domain; bit k of the result is set when the set's
  /// variable k was held.
  std::uint32_t constrain(T* s) const noexcept { return constrain_each(s, std::index_sequence_for<Models...>{}); }

 private:
  template <std::size_t I, typename C>
  ATTSIM_ALWAYS_INLINE void sum_one(const C& c, const T* s, T* ds, T& s0, T& s1, T& s2) const noexcept {
    using M = std::tuple_element_t<I, Tuple>;
    const M& m = std::get<I>(models);
    constexpr int n = model_state_size<M>;
    if constexpr (n == 0) {
      if (m.enabled) {
        const Vec3<T> v = m.torque(c);
        s0 += v(0);
        s1 += v(1);
        s2 += v(2);
      }
    } else {
      constexpr int o = state_offset<I>();
      if (m.enabled) {
        const Vec3<T> v = m.torque(c, s + o, ds + o);
        s0 += v(0);
        s1 += v(1);
        s2 += v(2);
      } else {
        for (int k = 0; k < n; ++k) ds[o + k] = T(0);
      }
    }
  }
  template <typename C, std::size_t... I>
  ATTSIM_ALWAYS_INLINE void sum_each(const C& c, const T* s, T* ds, T& s0, T& s1, T& s2,
                                     std::index_sequence<I...>) const noexcept {
    (sum_one<I>(c, s, ds, s0, s1, s2), ...);
  }

  template <std::size_t I, typename C> Vec3<T> one(const C& c, const T* s) const noexcept {
    using M = std::tuple_element_t<I, Tuple>;
    const M& m = std::get<I>(models);
    if (!m.enabled) return Vec3<T>::Zero();
    constexpr int n = model_state_size<M>;
    if constexpr (n == 0) {
      return m.torque(c);
    } else {
      T unused[static_cast<std::size_t>(n)];  // the state's derivative, not wanted here
      return m.torque(c, s + state_offset<I>(), unused);
    }
  }
  template <typename C, std::size_t... I>
  void each_indexed(const C& c, const T* s, Vec3<T> (&out)[size], std::index_sequence<I...>) const noexcept {
    ((out[I] = one<I>(c, s)), ...);
  }

  template <std::size_t I, typename C> void init_one(const C& c, T* s) const noexcept {
    using M = std::tuple_element_t<I, Tuple>;
    constexpr int n = model_state_size<M>;
    if constexpr (n > 0) {
      const M& m = std::get<I>(models);
      constexpr int o = state_offset<I>();
      for (int k = 0; k < n; ++k) s[o + k] = T(0);
      if (m.enabled) m.initial_state(c, s + o);
    }
  }
  template <typename C, std::size_t... I> void init_each(const C& c, T* s, std::index_sequence<I...>) const noexcept {
    (init_one<I>(c, s), ...);
  }

  template <std::size_t I> std::uint32_t constrain_one(T* s) const noexcept {
    using M = std::tuple_element_t<I, Tuple>;
    if constexpr (model_state_size<M> > 0) {
      const M& m = std::get<I>(models);
      constexpr int o = state_offset<I>();
      return m.enabled ? (m.constrain(s + o) << o) : 0u;
    } else {
      return 0u;
    }
  }
  template <std::size_t... I> std::uint32_t constrain_each(T* s, std::index_sequence<I...>) const noexcept {
    std::uint32_t held = 0u;
    ((held |= constrain_one<I>(s)), ...);
    return held;
  }
};

}  // namespace attsim
