// attsim/dynamics/attitude_dynamics.hpp — the right-hand side: sys(x, dxdt, t).
//
// State x = (q_OB, omega_BN_B) (core/types.hpp). Equations (MODEL.md §2):
//   ω_rel = ω − ω0 Ŷ_B                      (omega_BO_B, relative to the orbital frame)
//   q̇_OB = ½ q_OB ⊗ (0, ω_rel)              (kinematics; reproduces dv_B/dt = v_B × ω_rel for v fixed in O)
//   J ω̇ = M − ω × J ω                       (Euler's equations, J = diag(A, B, C))
// The field and every torque are evaluated from the stage state and the stage time t.
#pragma once

#include "attsim/core/types.hpp"
#include "attsim/dynamics/torque_context.hpp"
#include "attsim/field/dipole_field.hpp"
#include "attsim/math/quaternion.hpp"
#include "attsim/orbit/circular_orbit.hpp"

namespace attsim {

template <typename T, typename TorqueSetT> struct AttitudeDynamics {
  Vec3<T> inertia = Vec3<T>::Ones();  //!< [kg m^2] principal moments (A, B, C)
  T omega0 = T(0);                    //!< [rad/s] orbital rate ω0 = sqrt(μ/R³)
  T arg_latitude0 = T(0);             //!< [rad] argument of latitude u at t = 0
  DipoleField<T> field;               //!< geomagnetic dipole on this orbit
  TorqueSetT torques;                 //!< the torque models

  /// Sets inertia, orbit and field from their parameters (torques are set separately).
  void set_orbit(const Vec3<T>& J, const CircularOrbit<T>& orbit, const DipoleFieldParams<T>& field_params) noexcept {
    inertia = J;
    omega0 = orbit.rate();
    arg_latitude0 = orbit.arg_latitude0;
    field = DipoleField<T>(field_params, orbit.radius, orbit.inclination);
  }

  /// Attitude, orbital axes and field in body axes for state x at time t [s].
  TorqueContext<T> context(const StateVector<T>& x, T t) const noexcept {
    TorqueContext<T> c;
    c.C_OB = dcm_from_quaternion<T>(x.template head<4>());
    c.X_B = c.C_OB.row(0).transpose();
    c.Y_B = c.C_OB.row(1).transpose();
    c.Z_B = c.C_OB.row(2).transpose();
    if (torques.any_magnetic_enabled()) {
      const Vec3<T> B_O = field.orbital(arg_latitude0 + omega0 * t);
      c.B_B = c.C_OB.transpose() * B_O;
    } else {
      c.B_B.setZero();
    }
    c.inertia = inertia;
    c.omega0 = omega0;
    c.t = t;
    return c;
  }

  /// Relative rate omega_BO_B [rad/s] for state x with its context c.
  Vec3<T> relative_rate(const StateVector<T>& x, const TorqueContext<T>& c) const noexcept {
    return x.template tail<3>() - omega0 * c.Y_B;
  }

  /// dxdt = f(x, t).
  void operator()(const StateVector<T>& x, StateVector<T>& dxdt, T t) const noexcept {
    const TorqueContext<T> c = context(x, t);
    const Vec3<T> w = x.template tail<3>();
    const Vec3<T> w_rel = relative_rate(x, c);
    const Vec4<T> q = x.template head<4>();
    const Vec4<T> w_rel_q(T(0), w_rel(0), w_rel(1), w_rel(2));
    dxdt.template head<4>() = T(0.5) * quaternion_multiply<T>(q, w_rel_q);
    const Vec3<T> h = inertia.cwiseProduct(w);
    const Vec3<T> M = torques.total(c);
    dxdt.template tail<3>() = (M - w.cross(h)).cwiseQuotient(inertia);
  }
};

}  // namespace attsim
