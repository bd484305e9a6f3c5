// attsim/dynamics/torque_set.hpp — a compile-time set of torque models, summed by a fold.
//
// A torque model is a plain struct with `bool enabled`, `Vec3<T> torque(const TorqueContext<T>&) const
// noexcept`, `T potential(const TorqueContext<T>&) const noexcept`, `static constexpr bool magnetic`
// and `Status validate() const noexcept`. No base class, no function pointers: the set is a tuple and
// every call below is resolved at compile time.
#pragma once

#include <cstddef>
#include <tuple>
#include <utility>

#include "attsim/core/inline.hpp"
#include "attsim/core/status.hpp"
#include "attsim/dynamics/torque_context.hpp"

namespace attsim {

template <typename T, typename... Torques> struct TorqueSet {
  static constexpr std::size_t size = sizeof...(Torques);  //!< number of models in the set

  std::tuple<Torques...> models;  //!< the models, each with its own parameters and `enabled` flag

  /// Sum of the enabled torques [N m], in tuple order. Always inlined into the right-hand side (its one
  /// caller) and accumulated in three scalars: a Vec3 accumulator was kept in memory and re-read with
  /// partial vector loads, a store-to-load round trip on the path of every RK stage.
  ATTSIM_ALWAYS_INLINE Vec3<T> total(const TorqueContext<T>& c) const noexcept {
    T s0 = T(0), s1 = T(0), s2 = T(0);
    const auto add = [&](const Vec3<T>& v) {
      s0 += v(0);
      s1 += v(1);
      s2 += v(2);
    };
    std::apply([&](const auto&... m) { ((m.enabled ? add(m.torque(c)) : void()), ...); }, models);
    return Vec3<T>(s0, s1, s2);
  }

  /// Each model's torque [N m] in tuple order; zero for a disabled model.
  void contributions(const TorqueContext<T>& c, Vec3<T> (&out)[size]) const noexcept {
    each_indexed(c, out, std::index_sequence_for<Torques...>{});
  }

  /// Sum of the enabled models' potentials [J] (their terms of the Jacobi integral).
  T potential(const TorqueContext<T>& c) const noexcept {
    T sum = T(0);
    std::apply([&](const auto&... m) { ((sum += m.enabled ? m.potential(c) : T(0)), ...); }, models);
    return sum;
  }

  /// True when an enabled model depends on the geomagnetic field.
  bool any_magnetic_enabled() const noexcept {
    return std::apply([](const auto&... m) { return ((m.enabled && m.magnetic) || ... || false); }, models);
  }

  /// First non-ok status of the models' own validation, in tuple order.
  Status validate() const noexcept {
    Status s = Status::ok;
    std::apply([&](const auto&... m) { ((s = (s == Status::ok ? m.validate() : s)), ...); }, models);
    return s;
  }

 private:
  template <std::size_t... I>
  void each_indexed(const TorqueContext<T>& c, Vec3<T> (&out)[size], std::index_sequence<I...>) const noexcept {
    ((out[I] = std::get<I>(models).enabled ? std::get<I>(models).torque(c) : Vec3<T>(Vec3<T>::Zero())), ...);
  }
};

}  // namespace attsim
