// attsim/integrators/rk4.hpp — the classical fourth-order Runge–Kutta stepper.
//
// The stepper owns its stage buffers (the stage derivative and the weighted sum of derivatives, reused
// every step); the stage states are formed in the output vector, which the last line overwrites with
// the result. The system is any callable sys(x, dxdt, t) on a fixed-size vector. One call computes
// the step's increment dx = x(t + dt) − x(t) (or the new state) into a separate output, so the caller
// can reject the result and keep x, and can add the increment through a compensated sum
// (integrators/compensated_sum.hpp) instead of rounding it into x. Every stage evaluates the system
// afresh at its own state and time.
// After each stage one pass over the components adds the stage's derivative into the weighted sum and
// forms the next stage state (unrolled at compile time): every derivative component is read once.
#pragma once

#include <cstddef>
#include <utility>

#include "attsim/core/inline.hpp"

namespace attsim {

template <typename Vector> class Rk4 {
 public:
  static constexpr int order = 4;  //!< global order of accuracy

  /// dx = x(t + dt) − x(t), the increment (dt/6)(k1 + 2 k2 + 2 k3 + k4) of one step from x(t) for
  /// dx/dt = sys(x, t), as a vector of its own: it is never rounded into x here. dx may not alias x.
  template <typename System, typename T>
  void increment(const System& sys, const Vector& x, T t, T dt, Vector& dx) noexcept {
    constexpr auto all = std::make_index_sequence<static_cast<std::size_t>(Vector::SizeAtCompileTime)>{};
    const T half = dt / T(2);
    sys(x, k_, t);
    first_stage(x, half, dx, all);  // sum = k1, stage 2 state x + (dt/2) k1
    sys(dx, k_, t + half);
    next_stage(x, half, dx, all);   // sum += 2 k2, stage 3 state x + (dt/2) k2
    sys(dx, k_, t + half);
    next_stage(x, dt, dx, all);     // sum += 2 k3, stage 4 state x + dt k3
    sys(dx, k_, t + dt);
    dx = (dt / T(6)) * (sum_ + k_);
  }

  /// x_next = x(t + dt): the increment rounded into the state (plain summation). x_next may not alias x.
  template <typename System, typename T>
  void step(const System& sys, const Vector& x, T t, T dt, Vector& x_next) noexcept {
    increment(sys, x, t, dt, x_next);
    x_next += x;
  }

 private:
  /// sum = k; stage = x + h k, component by component.
  template <typename T, std::size_t... I>
  ATTSIM_ALWAYS_INLINE void first_stage(const Vector& x, T h, Vector& stage, std::index_sequence<I...>) noexcept {
    ((sum_(I) = k_(I), stage(I) = x(I) + h * k_(I)), ...);
  }
  /// sum += 2 k; stage = x + h k, component by component.
  template <typename T, std::size_t... I>
  ATTSIM_ALWAYS_INLINE void next_stage(const Vector& x, T h, Vector& stage, std::index_sequence<I...>) noexcept {
    ((sum_(I) += T(2) * k_(I), stage(I) = x(I) + h * k_(I)), ...);
  }

  Vector k_ = Vector::Zero();    //!< derivative at the current stage
  Vector sum_ = Vector::Zero();  //!< k1 + 2 k2 + 2 k3 accumulated
};

}  // namespace attsim
