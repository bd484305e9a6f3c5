// attsim/sim/simulator.hpp — the on-board propagator: validated set-up, fixed-step RK4, telemetry.
//
// Usage:   attsim::Simulator<float> sim;            // no allocation, ever
//          if (sim.init(params) != attsim::Status::ok) { ... }
//          sim.step(10);                             // ten steps of params.dt
//          attsim::Vec4<float> q = sim.q_OB();
// step(n) is all-or-nothing: either n steps are taken, or the state, the time and the tick count are
// left exactly as they were and the error is returned (and latched: later steps return
// simulator_faulted until init() is called again). A step fails with non_finite_state when the new
// state, the quaternion's squared norm, or the time at the end of the call would not be a finite number.
//
// The state update is compensated (integrators/compensated_sum.hpp): the state is carried as x + e,
// so the rounding of x + dx is not lost at every step. The stored quaternion is not renormalised at
// every step (a renormalisation rounds q again, which is exactly what the compensation removes): the
// direction cosines divide by |q|², so every result is independent of |q|, and q is brought back to
// unit norm, with its error term, only when | |q|² − 1 | exceeds renormalise_above.
// q_OB() reads the quaternion out normalised.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include "attsim/core/status.hpp"
#include "attsim/core/types.hpp"
#include "attsim/dynamics/attitude_dynamics.hpp"
#include "attsim/dynamics/jacobi_integral.hpp"
#include "attsim/dynamics/torque_set.hpp"
#include "attsim/integrators/compensated_sum.hpp"
#include "attsim/integrators/rk4.hpp"
#include "attsim/math/angles.hpp"
#include "attsim/sim/simulator_params.hpp"
#include "attsim/sim/tick_clock.hpp"

namespace attsim {

/// The standard torque set, in telemetry order.
template <typename T>
using StandardTorques =
    TorqueSet<T, GravityGradient<T>, PermanentDipole<T>, InducedMagnetization<T>, AerodynamicDrag<T>>;

/// Per-torque body-axis torques at the current state [N m], in StandardTorques order.
template <typename T> struct TorqueTelemetry {
  Vec3<T> gravity_gradient;  //!< [N m]
  Vec3<T> magnet;            //!< [N m]
  Vec3<T> shell;             //!< [N m]
  Vec3<T> aero;              //!< [N m]
  Vec3<T> total;             //!< [N m] sum of the enabled ones
};

template <typename T> class Simulator {
 public:
  using Dynamics = AttitudeDynamics<T, StandardTorques<T>>;

  static constexpr std::uint32_t max_steps_per_call = 1u << 24;  //!< step(n) refuses larger n
  /// [-] bound on | |q|² − 1 | of the stored quaternion; past it, step() renormalises q. 2^-10 keeps q
  /// far inside the range where |q|² is accurate, and RK4 on a slow attitude motion drifts |q| by less
  /// than 1e-4 over 10^5 steps, so the renormalisation is rare.
  static constexpr T renormalise_above = T(0.0009765625);  // 2^-10, exact in every scalar

  /// Validates p and sets the simulator up; on error the simulator is left as it was.
  Status init(const SimulatorParams<T>& p) noexcept {
    const Status s = validate(p);
    if (s != Status::ok) return s;
    // p is valid: from here on nothing can fail, so the members are written in place.
    sys_.set_orbit(p.inertia, p.orbit, p.field);
    sys_.torques.models = std::make_tuple(p.gravity_gradient, p.magnet, p.shell, p.aero);
    const Vec4<T> q_scaled = p.q_OB / p.q_OB.cwiseAbs().maxCoeff();
    x_.template head<4>() = q_scaled / q_scaled.norm();
    x_.template tail<3>() = p.omega_BN_B;
    e_.setZero();
    clock_.t0 = p.t0;
    clock_.dt = p.dt;
    clock_.ticks = 0;
    initialised_ = true;
    faulted_ = false;
    return Status::ok;
  }

  /// Advances n steps of dt (all or nothing; see the file comment).
  Status step(std::uint32_t n = 1) noexcept {
    if (!initialised_) return Status::not_initialised;
    if (faulted_) return Status::simulator_faulted;
    if (n > max_steps_per_call || n > TickClock<T>::max_ticks - clock_.ticks) return Status::step_count_too_large;
    // |t0 + k dt| is largest at an end of [ticks, ticks + n], and the start is finite: check the end.
    if (!is_finite(clock_.t0 + static_cast<T>(clock_.ticks + n) * clock_.dt)) {
      faulted_ = true;
      return Status::non_finite_state;
    }
    const StateVector<T> x_start = x_, e_start = e_;
    const std::uint32_t ticks_start = clock_.ticks;
    for (std::uint32_t i = 0; i < n; ++i) {
      StateVector<T> dx;
      stepper_.increment(sys_, x_, clock_.time(), clock_.dt, dx);
      compensated_add(x_, e_, dx);
      const T q_norm2 = x_.template head<4>().squaredNorm();
      if (!(std::fabs(q_norm2 - T(1)) <= renormalise_above)) {
        // q and its error term are scaled together, so the compensation is kept; the products' own
        // rounding (half an ulp) is paid once per renormalisation, which is rare. (Adding the correction
        // q (1/|q| − 1) through the compensated sum instead cancels q to zero when |q| is far from 1.)
        // Outside the normal range, |q|² is zero or inaccurate: that is a failure below.
        const T inv = T(1) / std::sqrt(q_norm2);
        x_.template head<4>() *= inv;
        e_.template head<4>() *= inv;
      }
      if (!all_finite(x_) || !(q_norm2 >= std::numeric_limits<T>::min()) ||
          !(q_norm2 <= std::numeric_limits<T>::max())) {
        x_ = x_start;
        e_ = e_start;
        clock_.ticks = ticks_start;
        faulted_ = true;
        return Status::non_finite_state;
      }
      ++clock_.ticks;
    }
    return Status::ok;
  }

  bool initialised() const noexcept { return initialised_; }  //!< init() succeeded
  bool faulted() const noexcept { return faulted_; }          //!< a step failed since init()

  /// [-] attitude of B in O, unit (the stored quaternion's norm is within renormalise_above of 1).
  Vec4<T> q_OB() const noexcept {
    const Vec4<T> q = x_.template head<4>();
    return q / std::sqrt(q.squaredNorm());
  }
  Vec3<T> omega_BN_B() const noexcept { return x_.template tail<3>(); }    //!< [rad/s] absolute rate
  const StateVector<T>& state() const noexcept { return x_; }             //!< stored (q_OB, omega_BN_B)
  const StateVector<T>& error_term() const noexcept { return e_; }        //!< what rounding x_ has lost
  T time() const noexcept { return clock_.time(); }                       //!< [s] current time
  std::uint32_t ticks() const noexcept { return clock_.ticks; }           //!< [-] steps since init
  const Dynamics& dynamics() const noexcept { return sys_; }              //!< the right-hand side

  /// [-] v_O = C_OB v_B (from the stored quaternion: the direction cosines divide by |q|² themselves).
  Mat3<T> C_OB() const noexcept { return dcm_from_quaternion<T>(x_.template head<4>()); }
  Vec3<T> angles() const noexcept { return angles_from_dcm<T>(C_OB()); }         //!< [rad] (α, β, γ)

  /// omega_BO_B [rad/s], the rate relative to the orbital frame.
  Vec3<T> omega_BO_B() const noexcept { return sys_.relative_rate(x_, sys_.context(x_, time())); }

  /// Jacobi integral E [J] into `out`; energy_undefined (out untouched) when it is not an integral,
  /// non_finite_state (out untouched) when it overflows at this state.
  Status energy(T& out) const noexcept {
    if (!initialised_) return Status::not_initialised;
    if (!jacobi_integral_defined(sys_)) return Status::energy_undefined;
    const T e = jacobi_integral(sys_, x_, time());
    if (!is_finite(e)) return Status::non_finite_state;
    out = e;
    return Status::ok;
  }

  /// Each torque at the current state and time [N m].
  TorqueTelemetry<T> torques() const noexcept {
    const TorqueContext<T> c = sys_.context(x_, time());
    Vec3<T> each[StandardTorques<T>::size];
    sys_.torques.contributions(c, each);
    // A disabled model contributes an exact zero, so this is the sum the right-hand side forms, in the
    // same order.
    Vec3<T> total = each[0];
    for (std::size_t i = 1; i < StandardTorques<T>::size; ++i) total += each[i];
    return TorqueTelemetry<T>{each[0], each[1], each[2], each[3], total};
  }

 private:
  Dynamics sys_;                               //!< right-hand side with its parameters
  Rk4<StateVector<T>> stepper_;                //!< RK4 stage buffers
  StateVector<T> x_ = StateVector<T>::Zero();  //!< current (q_OB, omega_BN_B), |q|² within 1 ± renormalise_above
  StateVector<T> e_ = StateVector<T>::Zero();  //!< error term: the state is x_ + e_ (compensated_add)
  TickClock<T> clock_;                         //!< t = t0 + ticks·dt
  bool initialised_ = false;                   //!< init() succeeded
  bool faulted_ = false;                       //!< a step failed
};

}  // namespace attsim
