// odeint_runner.hpp — the firmware's right-hand side integrated by Boost.Odeint's runge_kutta4.
//
// The off-the-shelf choice: odeint's classical RK4 stepper on the firmware's own state vector
// (Eigen fixed-size, vector_space_algebra) with the firmware's AttitudeDynamics as the system, so the
// only difference from attsim::Simulator is the stepper. Like the simulator it renormalises q_OB after
// each step and keeps time as t0 + k·dt. State (q_OB, omega_BN_B), SI units.
#pragma once

#include <cstdint>

#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>  // after odeint.hpp, as odeint documents

#include "attsim/sim/simulator.hpp"

namespace attsim::host::bench {

template <typename T> class OdeintRunner {
 public:
  using State = StateVector<T>;  //!< (q_OB, omega_BN_B)
  using Stepper = boost::numeric::odeint::runge_kutta4<State, T, State, T,
                                                       boost::numeric::odeint::vector_space_algebra>;

  /// Takes the right-hand side and the initial state of an initialised simulator.
  explicit OdeintRunner(const Simulator<T>& sim, T dt)
      : sys_(sim.dynamics()), x_(sim.state()), t0_(sim.time()), dt_(dt) {}

  /// One step of dt, quaternion renormalised afterwards.
  void step() {
    stepper_.do_step(sys_, x_, t0_ + static_cast<T>(ticks_) * dt_, dt_);
    x_.template head<4>().normalize();
    ++ticks_;
  }

  const State& state() const { return x_; }  //!< current (q_OB, omega_BN_B)

 private:
  typename Simulator<T>::Dynamics sys_;  //!< the firmware's sys(x, dxdt, t)
  Stepper stepper_;                      //!< odeint's RK4 with its own stage buffers
  State x_;                              //!< current state
  T t0_;                                 //!< [s] time at tick 0
  T dt_;                                 //!< [s] step
  std::uint64_t ticks_ = 0;              //!< steps taken
};

}  // namespace attsim::host::bench
