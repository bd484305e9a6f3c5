// attsim/dynamics/attitude_dynamics.hpp — the right-hand side: sys(x, dxdt, t).
//
// State x = (q_OB, omega_BN_B, models' variables) (dynamics/model.hpp). Equations (docs/model.md §2):
//   ω_rel = ω − ω0 Ŷ_B                      (omega_BO_B, relative to the orbital frame)
//   q̇_OB = ½ q_OB ⊗ (0, ω_rel)              (kinematics; reproduces dv_B/dt = v_B × ω_rel for v fixed in O)
//   J ω̇ = M − ω × J ω                       (Euler's equations, J = diag(A, B, C):
//                                           A ω̇_x = M_x + (B − C) ω_y ω_z, and cyclically)
//   ṡ = the models' own state equations (dynamics/model_set.hpp)
// The field, the rates and every torque are evaluated from the stage state and the stage time t.
// Cost (docs/performance.md): one direction-cosine matrix per evaluation, shared by the kinematics,
// the field and every torque through the TorqueContext; the field is rotated into body axes only when
// a magnetic torque is on, and with a field constant in O (equatorial orbit) that is three products;
// Euler's equations multiply by the reciprocal moments, rounded once at set-up (see the note there).
#pragma once

#include <type_traits>

#include "attsim/core/inline.hpp"
#include "attsim/core/types.hpp"
#include "attsim/dynamics/model.hpp"
#include "attsim/dynamics/torque_context.hpp"
#include "attsim/field/dipole_field.hpp"
#include "attsim/math/quaternion.hpp"
#include "attsim/orbit/circular_orbit.hpp"

namespace attsim {

/// FieldT is the geomagnetic field policy: DipoleField<T> (docs/model.md §4) or IgrfField<T, N>
/// (field/igrf_field.hpp); it has set(params, orbit), orbital(u, t), orbital_and_rate(u, t, ω0, B, Ḃ),
/// constant_in_orbit_frame() and rate_normal_is_zero (true when dB_O/dt never has a Ŷ component).
template <typename T, typename ModelSetT, typename FieldT = DipoleField<T>> struct AttitudeDynamics {
  using Field = FieldT;                                           //!< the field policy
  static constexpr int state_size = 7 + ModelSetT::state_size;  //!< attitude, rate and models' variables
  using State = ExtendedState<T, ModelSetT::state_size>;          //!< the integrated state
  /// What the models read: RateContext where a model of the set may need the rates, else TorqueContext.
  using Context = std::conditional_t<ModelSetT::may_need_rates, RateContext<T>, TorqueContext<T>>;

  Vec3<T> inertia = Vec3<T>::Ones();      //!< [kg m^2] principal moments (A, B, C); set through set_orbit
  Vec3<T> inv_inertia = Vec3<T>::Ones();  //!< [1/(kg m^2)] (1/A, 1/B, 1/C), rounded once by set_orbit
  T omega0 = T(0);                        //!< [rad/s] orbital rate ω0 = sqrt(μ/R³)
  T arg_latitude0 = T(0);                 //!< [rad] argument of latitude u at t = 0
  FieldT field;                           //!< geomagnetic field on this orbit (the policy)
  ModelSetT torques;                     //!< the models (torques and their states)

  /// Sets inertia, orbit and field from their parameters (torques are set separately).
  void set_orbit(const Vec3<T>& J, const CircularOrbit<T>& orbit, const typename FieldT::Params& field_params) noexcept {
    inertia = J;
    inv_inertia = J.cwiseInverse();
    omega0 = orbit.rate();
    arg_latitude0 = orbit.arg_latitude0;
    field.set(field_params, orbit);
  }

  /// Attitude, orbital axes, field (and, when a model needs them, rates) for state x at time t [s].
  Context context(const State& x, T t) const noexcept { return stage_context(x, t); }

  /// context(x, t), always inlined: the right-hand side's own copy, whose context stays in registers
  /// (core/inline.hpp); telemetry and the Jacobi integral share the out-of-line context() (less flash).
  ATTSIM_ALWAYS_INLINE Context stage_context(const State& x, T t) const noexcept {
    Context c;
    [[maybe_unused]] Vec3<T> dB_O_dt;  // [T/s] rate of the orbital components of the field (rates formed)
    c.C_OB = dcm_from_quaternion<T>(x.template head<4>());
    c.X_B = c.C_OB.row(0).transpose();
    c.Y_B = c.C_OB.row(1).transpose();
    c.Z_B = c.C_OB.row(2).transpose();
    if (torques.any_magnetic_enabled()) {
      // B_B = C_OBᵀ B_O, the rows of C_OB weighted by B_O; along Ŷ only when the field is constant in O
      // (then u(t) is not needed either).
      if (field.constant_in_orbit_frame()) {
        c.B_B = field.orbital(T(0), T(0))(1) * c.Y_B;
        if constexpr (ModelSetT::may_need_rates) dB_O_dt.setZero();
      } else {
        Vec3<T> B_O;
        if constexpr (ModelSetT::may_need_rates) {
          if (torques.any_rates_enabled()) {
            field.orbital_and_rate(arg_latitude0 + omega0 * t, t, omega0, B_O, dB_O_dt);
          } else {
            B_O = field.orbital(arg_latitude0 + omega0 * t, t);
            dB_O_dt.setZero();  // not read: no model on needs the rates
          }
        } else {
          B_O = field.orbital(arg_latitude0 + omega0 * t, t);
        }
        c.B_B = B_O(0) * c.X_B + B_O(1) * c.Y_B + B_O(2) * c.Z_B;
      }
    } else {
      c.B_B.setZero();
      if constexpr (ModelSetT::may_need_rates) dB_O_dt.setZero();
    }
    c.inertia = inertia;
    c.omega0 = omega0;
    c.t = t;
    if constexpr (ModelSetT::may_need_rates) {
      if (torques.any_rates_enabled()) {
        // dB_B/dt = C_OBᵀ dB_O/dt − omega_BO_B × B_B (the body turns under the field).
        c.omega_BN_B = x.template segment<3>(4);
        c.omega_BO_B = c.omega_BN_B - omega0 * c.Y_B;
        if constexpr (FieldT::rate_normal_is_zero) {  // the dipole: dB_O/dt has no Ŷ component
          c.dB_B_dt = dB_O_dt(0) * c.X_B + dB_O_dt(2) * c.Z_B - c.omega_BO_B.cross(c.B_B);
        } else {
          c.dB_B_dt = dB_O_dt(0) * c.X_B + dB_O_dt(1) * c.Y_B + dB_O_dt(2) * c.Z_B - c.omega_BO_B.cross(c.B_B);
        }
      } else {
        c.omega_BN_B.setZero();
        c.omega_BO_B.setZero();
        c.dB_B_dt.setZero();
      }
    }
    return c;
  }

  /// The field B_B [T] in body axes at state x and time t, whether or not a magnetic model is on (what
  /// an ideal magnetometer reads); the same expressions as the stage's field, so it equals c.B_B.
  Vec3<T> field_body(const State& x, T t) const noexcept {
    const Mat3<T> C_OB = dcm_from_quaternion<T>(x.template head<4>());
    const Vec3<T> X_B = C_OB.row(0).transpose(), Y_B = C_OB.row(1).transpose(), Z_B = C_OB.row(2).transpose();
    if (field.constant_in_orbit_frame()) return field.orbital(T(0), T(0))(1) * Y_B;
    const Vec3<T> B_O = field.orbital(arg_latitude0 + omega0 * t, t);
    return B_O(0) * X_B + B_O(1) * Y_B + B_O(2) * Z_B;
  }

  /// True when an enabled model reads the rates (false at compile time for a set that never does).
  bool rates_needed() const noexcept {
    if constexpr (ModelSetT::may_need_rates) {
      return torques.any_rates_enabled();
    } else {
      return false;
    }
  }

  /// Relative rate omega_BO_B [rad/s] for state x with its context c.
  Vec3<T> relative_rate(const State& x, const TorqueContext<T>& c) const noexcept {
    return x.template segment<3>(4) - omega0 * c.Y_B;
  }

  /// dxdt = f(x, t).
  void operator()(const State& x, State& dxdt, T t) const noexcept {
    const Context c = stage_context(x, t);
    const T w0 = x(4), w1 = x(5), w2 = x(6);
    // q̇ = q ⊗ (0, ω_rel/2), written out: the zero scalar part costs nothing.
    const T h0 = T(0.5) * (w0 - omega0 * c.Y_B(0));
    const T h1 = T(0.5) * (w1 - omega0 * c.Y_B(1));
    const T h2 = T(0.5) * (w2 - omega0 * c.Y_B(2));
    const T qw = x(0), qx = x(1), qy = x(2), qz = x(3);
    dxdt(0) = -(qx * h0 + qy * h1 + qz * h2);
    dxdt(1) = qw * h0 + qy * h2 - qz * h1;
    dxdt(2) = qw * h1 - qx * h2 + qz * h0;
    dxdt(3) = qw * h2 + qx * h1 - qy * h0;
    // ω̇ = J⁻¹ (M − ω × J ω) in Euler's component form, A ω̇_x = M_x + (B − C) ω_y ω_z and cyclically:
    // the gyroscopic term is formed from the difference of the moments, which is exact when they are
    // within a factor 2 (Sterbenz), so an axisymmetric body (A = B) gets exactly none about its axis.
    // (Written as ω_y C ω_z − ω_z B ω_y the term carries the rounding of two products even at A = B; in
    // float that noise, grown by the motion, is most of the float error of an axisymmetric satellite:
    // docs/performance.md.)
    const Vec3<T> M = torques.total(c, x.data() + 7, dxdt.data() + 7);
    const T d0 = inertia(1) - inertia(2), d1 = inertia(2) - inertia(0), d2 = inertia(0) - inertia(1);
    // Multiplied by the stored 1/J rather than divided: a division is the slowest operation on the path
    // of every stage. The rounded reciprocal makes this the body whose moments are within half an ulp of
    // (A, B, C) (6e-8 relative in float), far below what any inertia is known to (docs/performance.md).
    dxdt(4) = (M(0) + d0 * (w1 * w2)) * inv_inertia(0);
    dxdt(5) = (M(1) + d1 * (w2 * w0)) * inv_inertia(1);
    dxdt(6) = (M(2) + d2 * (w0 * w1)) * inv_inertia(2);
  }
};

}  // namespace attsim
