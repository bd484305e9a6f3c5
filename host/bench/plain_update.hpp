// plain_update.hpp — the firmware's right-hand side and RK4 with the plain state update, as the
// baseline of the compensated one: each step's increment rounded into the state (Rk4::step) and the
// quaternion renormalised at every step. Only the update differs from Simulator<T>::step; the same
// initialised simulator supplies the right-hand side, the initial state and the clock.
#pragma once

#include <cstdint>

#include "attsim/integrators/rk4.hpp"
#include "attsim/sim/simulator.hpp"

namespace attsim::host::bench {

template <typename T> class PlainUpdateRun {
 public:
  /// From an initialised simulator (its parameters, state and time) and its step dt [s].
  PlainUpdateRun(const Simulator<T>& sim, T dt) : sys_(sim.dynamics()), x_(sim.state()), t0_(sim.time()), dt_(dt) {}

  /// n plain steps; false when the state stops being finite.
  bool step(std::uint32_t n) {
    for (std::uint32_t i = 0; i < n; ++i) {
      StateVector<T> x_next;
      stepper_.step(sys_, x_, t0_ + static_cast<T>(ticks_) * dt_, dt_, x_next);
      Vec4<T> q = x_next.template head<4>();
      q *= inverse_norm(q.squaredNorm());
      x_next.template head<4>() = q;
      if (!all_finite(x_next)) return false;
      x_ = x_next;
      ++ticks_;
    }
    return true;
  }

  Vec4<T> q_OB() const { return x_.template head<4>(); }        //!< [-] unit attitude of B in O
  Vec3<T> omega_BN_B() const { return x_.template tail<3>(); }  //!< [rad/s]
  const StateVector<T>& state() const { return x_; }           //!< (q_OB, omega_BN_B)

 private:
  typename Simulator<T>::Dynamics sys_;  //!< the firmware's right-hand side
  Rk4<StateVector<T>> stepper_;          //!< RK4 stage buffer
  StateVector<T> x_;                     //!< current state
  T t0_, dt_;                            //!< [s] start time and step
  std::uint64_t ticks_ = 0;              //!< steps taken
};

}  // namespace attsim::host::bench
