// attsim/integrators/rk4.hpp — the classical fourth-order Runge–Kutta stepper.
//
// The stepper owns its stage buffers (the stage derivative and the weighted sum of derivatives, reused
// every step); the stage states are formed in the output vector, which the last line overwrites with
// the result. The system is any callable sys(x, dxdt, t). One call advances x(t) to x(t + dt) into a
// separate output, so the caller can reject the result and keep x. Every stage evaluates the system
// afresh at its own state and time.
#pragma once

namespace attsim {

template <typename Vector> class Rk4 {
 public:
  static constexpr int order = 4;  //!< global order of accuracy

  /// x_next = x(t + dt) from x(t) for dx/dt = sys(x, t). x_next may not alias x.
  template <typename System, typename T>
  void step(const System& sys, const Vector& x, T t, T dt, Vector& x_next) noexcept {
    const T half = dt / T(2);
    sys(x, k_, t);
    sum_ = k_;
    x_next = x + half * k_;  // stage 2 state
    sys(x_next, k_, t + half);
    sum_ += T(2) * k_;
    x_next = x + half * k_;  // stage 3 state
    sys(x_next, k_, t + half);
    sum_ += T(2) * k_;
    x_next = x + dt * k_;  // stage 4 state
    sys(x_next, k_, t + dt);
    x_next = x + (dt / T(6)) * (sum_ + k_);
  }

 private:
  Vector k_ = Vector::Zero();    //!< derivative at the current stage
  Vector sum_ = Vector::Zero();  //!< k1 + 2 k2 + 2 k3 accumulated
};

}  // namespace attsim
