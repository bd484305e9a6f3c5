// attsim/sim/simulator.hpp — the on-board propagator: validated set-up, fixed-step RK4, telemetry.
//
// Usage:   attsim::Simulator<float> sim;            // no allocation, ever
//          if (sim.init(params) != attsim::Status::ok) { ... }
//          sim.step(10);                             // ten steps of params.dt
//          attsim::Vec4<float> q = sim.q_OB();
// step(n) is all-or-nothing: either n steps are taken, or the state, the time and the tick count are
// left exactly as they were and the error is returned. A step fails with non_finite_state when the new
// state, the quaternion's squared norm, or the time at the end of the call would not be a finite number;
// that error is latched (later steps return simulator_faulted until init() is called again), while a call
// refused before stepping (not_initialised, step_count_too_large) changes nothing and latches nothing.
//
// The state update is compensated (integrators/compensated_sum.hpp): the state is carried as x + e,
// so the rounding of x + dx is not lost at every step. After every step the quaternion q + e is brought
// back to unit norm through its error term (integrators/compensated_unit_norm.hpp), so q is not rounded
// again; only past | |q|² − 1 | = renormalise_above (a spin too fast for the step) are q and e scaled.
// The direction cosines divide by |q|², so no result depends on the stored |q| itself.
// q_OB() reads the quaternion out normalised.
//
// Simulator<T, Models> runs any model set (dynamics/model_set.hpp, sim/model_sets.hpp names three): init(p, extra...)
// takes the standard torques from p and each further model from `extra` (matched by type; a model of the
// set given by neither is default-constructed, i.e. off). Models with state are integrated by the same
// RK4 step; after each step their states are brought back into their domains (held_mask() tells which
// variables ever had to be held since init).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "attsim/core/status.hpp"
#include "attsim/core/types.hpp"
#include "attsim/dynamics/attitude_dynamics.hpp"
#include "attsim/dynamics/jacobi_integral.hpp"
#include "attsim/dynamics/model_set.hpp"
#include "attsim/integrators/compensated_sum.hpp"
#include "attsim/integrators/compensated_unit_norm.hpp"
#include "attsim/integrators/rk4.hpp"
#include "attsim/math/angles.hpp"
#include "attsim/sim/standard_models.hpp"
#include "attsim/sim/simulator_params.hpp"
#include "attsim/sim/tick_clock.hpp"

namespace attsim {

template <typename T> struct CommandedDipole;  // the default inputs of set_command_* (sim/closed_loop_models.hpp)
template <typename T> struct CommandedTorque;

/// Each model's body-axis torque at the current state [N m], indexed as the set (Set::index_of<M>()).
template <typename Set> struct TorqueTelemetry {
  using T = typename Set::Scalar;  //!< scalar of the set
  Vec3<T> each[Set::size];         //!< [N m] one per model, zero for a disabled one
  Vec3<T> total;                   //!< [N m] sum of the enabled ones

  /// The torque of model type M [N m].
  template <typename M> const Vec3<T>& of() const noexcept { return each[Set::template index_of<M>()]; }
};

namespace detail {
/// Which model variables had to be held since init (only where the set has any).
template <bool> struct HeldMask {
  std::uint32_t held = 0;  //!< bit k: the set's variable k was held by constrain()
};
template <> struct HeldMask<false> {};
}  // namespace detail

template <typename T, typename Models = StandardModels<T>, typename Field = DipoleField<T>>
class Simulator : private detail::HeldMask<(Models::state_size > 0)> {
 public:
  using ModelSetType = Models;                     //!< the model set
  using FieldType = Field;                          //!< the field policy (DipoleField, IgrfField)
  using FieldParams = typename Field::Params;       //!< its parameters: p.field for the dipole, else an extra
  using Dynamics = AttitudeDynamics<T, Models, Field>;  //!< the right-hand side
  using State = typename Dynamics::State;           //!< (q_OB, omega_BN_B, models' variables)
  static constexpr int model_state_size = Models::state_size;  //!< models' variables after the attitude's 7

  static constexpr std::uint32_t max_steps_per_call = 1u << 24;  //!< step(n) refuses larger n
  /// [-] bound on | |q|² − 1 | of the stored quaternion past which step() scales q and e by 1/|q|
  /// before the correction through the error term (which is first order in | |q|² − 1 |). RK4 on an
  /// attitude motion the step resolves moves |q|² by far less in one step, so the scaling is rare.
  static constexpr T renormalise_above = T(0.0009765625);  // 2^-10, exact in every scalar

  /// Validates p and the extra models and sets the simulator up; on error the simulator is left as it
  /// was. The standard torques of the set come from p, every extra model replaces the set's model of its
  /// type, the others are default-constructed (off). A field policy other than the dipole takes its
  /// parameters (FieldParams, e.g. IgrfFieldParams: RAAN, epoch) as one more extra, default-constructed
  /// when not given; the dipole's are p.field.
  template <typename... Extra> Status init(const SimulatorParams<T>& p, const Extra&... extra) noexcept {
    static_assert(((Models::template contains<Extra>() || is_field_params<Extra>) && ...),
                  "every extra must be a model of the set or the field policy's parameters");
    Status s = validate(p);
    if (s != Status::ok) return s;
    if ((s = validate_extras(extra...)) != Status::ok) return s;
    // p and the extras are valid: from here on nothing can fail, so the members are written in place.
    if constexpr (std::is_same_v<FieldParams, DipoleFieldParams<T>>) {
      sys_.set_orbit(p.inertia, p.orbit, p.field);
    } else {
      sys_.set_orbit(p.inertia, p.orbit, field_params_of(extra...));
    }
    std::apply([&](auto&... m) { (from_params<Extra...>(m, p), ...); }, sys_.torques.models);
    (assign_extra(extra), ...);
    sys_.torques.prepare();
    const Vec4<T> q_scaled = p.q_OB / p.q_OB.cwiseAbs().maxCoeff();
    if constexpr (model_state_size > 0) x_.setZero();
    x_.template head<4>() = q_scaled / q_scaled.norm();
    x_.template segment<3>(4) = p.omega_BN_B;
    e_.setZero();
    if constexpr (model_state_size > 0) {
      sys_.torques.initial_state(sys_.context(x_, p.t0), x_.data() + 7);
      this->held = 0;
    }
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
    const State x_start = x_, e_start = e_;
    const std::uint32_t ticks_start = clock_.ticks;
    [[maybe_unused]] std::uint32_t held_now = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
      State dx;
      stepper_.increment(sys_, x_, clock_.time(), clock_.dt, dx);
      compensated_add(x_, e_, dx);
      const T q_norm2 = x_.template head<4>().squaredNorm();
      if (!(std::fabs(q_norm2 - T(1)) <= renormalise_above)) {
        // Far from unit norm (a spin too fast for the step): q and its error term are scaled together,
        // which pays the products' rounding (half an ulp) once. Outside the normal range, |q|² is zero
        // or inaccurate: that is a failure below.
        const T inv = T(1) / std::sqrt(q_norm2);
        x_.template head<4>() *= inv;
        e_.template head<4>() *= inv;
      }
      // Every step: the correction to unit norm goes into the error term, q is not rounded again.
      compensated_unit_norm(x_.data(), e_.data());
      if constexpr (model_state_size > 0) {
        // A variable held in its domain is exact there: its error term goes.
        const std::uint32_t h = sys_.torques.constrain(x_.data() + 7);
        if (h != 0u) {
          for (int k = 0; k < model_state_size; ++k)
            if ((h >> k) & 1u) e_(7 + k) = T(0);
          held_now |= h;
        }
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
    if constexpr (model_state_size > 0) this->held |= held_now;
    return Status::ok;
  }

  bool initialised() const noexcept { return initialised_; }  //!< init() succeeded
  bool faulted() const noexcept { return faulted_; }          //!< a step failed since init()

  /// [-] attitude of B in O, unit (the stored quaternion's norm is within renormalise_above of 1).
  Vec4<T> q_OB() const noexcept {
    const Vec4<T> q = x_.template head<4>();
    return q / std::sqrt(q.squaredNorm());
  }
  Vec3<T> omega_BN_B() const noexcept { return x_.template segment<3>(4); }  //!< [rad/s] absolute rate
  const State& state() const noexcept { return x_; }         //!< stored (q_OB, omega_BN_B, models')
  const State& error_term() const noexcept { return e_; }    //!< what rounding x_ has lost
  const Models& models() const noexcept { return sys_.torques; }  //!< the models as initialised

  /// Model M's state variables (model_state_size<M> of them, e.g. the rods' B_i [T]), null if it has none.
  template <typename M> const T* state_of() const noexcept {
    if constexpr (model_state_size_of<M>() > 0) {
      return x_.data() + 7 + Models::template state_offset<Models::template index_of<M>()>();
    } else {
      return nullptr;
    }
  }

  /// Bit k set when the set's model variable k (state()(7 + k)) had to be held in its domain by a step
  /// since init (a hysteresis rod's B at ±(1 − 4ε) B_s); 0 for a set without model variables.
  std::uint32_t held_mask() const noexcept {
    if constexpr (model_state_size > 0) {
      return this->held;
    } else {
      return 0u;
    }
  }
  T time() const noexcept { return clock_.time(); }                       //!< [s] current time
  std::uint32_t ticks() const noexcept { return clock_.ticks; }           //!< [-] steps since init
  const Dynamics& dynamics() const noexcept { return sys_; }              //!< the right-hand side

  /// [-] v_O = C_OB v_B (from the stored quaternion: the direction cosines divide by |q|² themselves).
  Mat3<T> C_OB() const noexcept { return dcm_from_quaternion<T>(x_.template head<4>()); }
  Vec3<T> angles() const noexcept { return angles_from_dcm<T>(C_OB()); }         //!< [rad] (α, β, γ)

  /// omega_BO_B [rad/s], the rate relative to the orbital frame.
  Vec3<T> omega_BO_B() const noexcept { return sys_.relative_rate(x_, sys_.context(x_, time())); }

  /// The geomagnetic field B_B [T] in body axes at the current state and time (a noiseless
  /// magnetometer), whether or not a magnetic model is on.
  Vec3<T> field_body() const noexcept { return sys_.field_body(x_, time()); }

  /// Holds the commanded dipole m_B [A m^2], body axes, from the next step on until it is changed (its
  /// torque m_B × B_B is evaluated at every RK stage with the stage's field); zero turns it off, which
  /// leaves exactly the steps of the plant without it. non_finite_parameter (nothing changed) when m_B
  /// is not finite, not_initialised before init (init clears every command). Needs a set with
  /// CommandedDipole<T> (ClosedLoopModels); a member template, so only a call with another set fails.
  template <typename Input = CommandedDipole<T>> Status set_command_dipole(const Vec3<T>& m_B) noexcept {
    return command<Input>(m_B);
  }

  /// Holds the commanded external torque tau_B [N m], body axes, from the next step on until changed;
  /// zero turns it off (as set_command_dipole). Needs a set with CommandedTorque<T> (ClosedLoopModels).
  template <typename Input = CommandedTorque<T>> Status set_command_torque(const Vec3<T>& tau_B) noexcept {
    return command<Input>(tau_B);
  }

  /// Jacobi integral E [J] into `out`; energy_undefined (out untouched) when it is not an integral (a
  /// non-conservative model is on, such as a nonzero command, or a magnetic one on an inclined orbit),
  /// non_finite_state (out untouched) when it overflows at this state.
  Status energy(T& out) const noexcept {
    if (!initialised_) return Status::not_initialised;
    if (!jacobi_integral_defined(sys_)) return Status::energy_undefined;
    const T e = jacobi_integral(sys_, x_, time());
    if (!is_finite(e)) return Status::non_finite_state;
    out = e;
    return Status::ok;
  }

  /// The conservative models' part of E [J] (kinetic, centrifugal and their potentials) into `out`,
  /// whether or not E is an integral; non_finite_state (out untouched) when it overflows.
  Status conservative_energy(T& out) const noexcept {
    if (!initialised_) return Status::not_initialised;
    const T e = jacobi_integral(sys_, x_, time());
    if (!is_finite(e)) return Status::non_finite_state;
    out = e;
    return Status::ok;
  }

  /// Each model's torque at the current state and time [N m].
  TorqueTelemetry<Models> torques() const noexcept {
    const typename Dynamics::Context c = sys_.context(x_, time());
    TorqueTelemetry<Models> out;
    sys_.torques.contributions(c, x_.data() + 7, out.each);
    // A disabled model contributes an exact zero, so this is the sum the right-hand side forms, in the
    // same order.
    out.total = out.each[0];
    for (std::size_t i = 1; i < Models::size; ++i) out.total += out.each[i];
    return out;
  }

 private:
  template <typename M> static constexpr int model_state_size_of() noexcept { return detail::StateSizeOf<M>::value; }

  template <typename M> Status command(const Vec3<T>& v) noexcept {
    static_assert(Models::template contains<M>(), "the model set has no such command input (use ClosedLoopModels)");
    if (!initialised_) return Status::not_initialised;
    return sys_.torques.template get<M>().command(v);
  }

  /// True for the field policy's parameters (an extra that is not a model).
  template <typename E>
  static constexpr bool is_field_params = std::is_same_v<E, FieldParams> && !std::is_same_v<FieldParams, DipoleFieldParams<T>>;

  /// The field parameters among the extras (the first given), default-constructed when none is.
  static FieldParams field_params_of() noexcept { return FieldParams{}; }
  template <typename E, typename... Rest>
  static FieldParams field_params_of(const E& e, const Rest&... rest) noexcept {
    if constexpr (is_field_params<E>) {
      return e;
    } else {
      static_cast<void>(e);
      return field_params_of(rest...);
    }
  }

  /// An extra model replaces the set's model of its type (the field's parameters were used by set_orbit).
  template <typename E> void assign_extra(const E& e) noexcept {
    if constexpr (!is_field_params<E>) sys_.torques.template get<E>() = e;
  }

  static Status validate_extras() noexcept { return Status::ok; }
  template <typename E, typename... Rest> static Status validate_extras(const E& e, const Rest&... rest) noexcept {
    const Status s = e.validate();
    return s != Status::ok ? s : validate_extras(rest...);
  }

  /// A standard torque from its member of p; a model given as an extra is left for its assignment; any
  /// other model default-constructed.
  template <typename... Extra, typename M> static void from_params(M& m, const SimulatorParams<T>& p) noexcept {
    if constexpr (std::is_same_v<M, GravityGradient<T>>) {
      m = p.gravity_gradient;
    } else if constexpr (std::is_same_v<M, PermanentDipole<T>>) {
      m = p.magnet;
    } else if constexpr (std::is_same_v<M, InducedMagnetization<T>>) {
      m = p.shell;
    } else if constexpr (std::is_same_v<M, AerodynamicDrag<T>>) {
      m = p.aero;
    } else if constexpr (!(std::is_same_v<M, Extra> || ...)) {
      m = M{};
    }
  }

  Dynamics sys_;                      //!< right-hand side with its parameters
  Rk4<State> stepper_;                //!< RK4 stage buffers
  State x_ = State::Zero();           //!< current (q_OB, omega_BN_B, models'), |q|² within 1 ± renormalise_above
  State e_ = State::Zero();           //!< error term: the state is x_ + e_ (compensated_add)
  TickClock<T> clock_;                         //!< t = t0 + ticks·dt
  bool initialised_ = false;                   //!< init() succeeded
  bool faulted_ = false;                       //!< a step failed
};

}  // namespace attsim
