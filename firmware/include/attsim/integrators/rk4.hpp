// attsim/integrators/rk4.hpp — the classical fourth-order Runge–Kutta stepper.
//
// The stepper owns its stage buffers (three state-sized vectors, reused every step); the system is any
// callable sys(x, dxdt, t). One call advances x(t) to x(t + dt) into a separate output, so the caller
// can reject the result and keep x. Every stage evaluates the system afresh at its own state and time.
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
    stage_ = x + half * k_;
    sys(stage_, k_, t + half);
    sum_ += T(2) * k_;
    stage_ = x + half * k_;
    sys(stage_, k_, t + half);
    sum_ += T(2) * k_;
    stage_ = x + dt * k_;
    sys(stage_, k_, t + dt);
    sum_ += k_;
    x_next = x + (dt / T(6)) * sum_;
  }

 private:
  Vector k_ = Vector::Zero();      //!< derivative at the current stage
  Vector stage_ = Vector::Zero();  //!< state at the current stage
  Vector sum_ = Vector::Zero();    //!< k1 + 2 k2 + 2 k3 + k4 accumulated
};

}  // namespace attsim
