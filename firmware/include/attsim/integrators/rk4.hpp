// attsim/integrators/rk4.hpp — the classical fourth-order Runge–Kutta stepper.
//
// The stepper owns its stage buffers (the stage derivative and the weighted sum of derivatives, reused
// every step); the stage states are formed in the output vector, which the last line overwrites with
// the result. The system is any callable sys(x, dxdt, t). One call computes
// the step's increment dx = x(t + dt) − x(t) (or the new state) into a separate output, so the caller
// can reject the result and keep x, and can add the increment through a compensated sum
// (integrators/compensated_sum.hpp) instead of rounding it into x. Every stage evaluates the system
// afresh at its own state and time.
#pragma once

namespace attsim {

template <typename Vector> class Rk4 {
 public:
  static constexpr int order = 4;  //!< global order of accuracy

  /// dx = x(t + dt) − x(t), the increment (dt/6)(k1 + 2 k2 + 2 k3 + k4) of one step from x(t) for
  /// dx/dt = sys(x, t), as a vector of its own: it is never rounded into x here. dx may not alias x.
  template <typename System, typename T>
  void increment(const System& sys, const Vector& x, T t, T dt, Vector& dx) noexcept {
    const T half = dt / T(2);
    sys(x, k_, t);
    sum_ = k_;
    dx = x + half * k_;  // stage 2 state
    sys(dx, k_, t + half);
    sum_ += T(2) * k_;
    dx = x + half * k_;  // stage 3 state
    sys(dx, k_, t + half);
    sum_ += T(2) * k_;
    dx = x + dt * k_;  // stage 4 state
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
  Vector k_ = Vector::Zero();    //!< derivative at the current stage
  Vector sum_ = Vector::Zero();  //!< k1 + 2 k2 + 2 k3 accumulated
};

}  // namespace attsim
