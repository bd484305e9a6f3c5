// attsim/sim/simulator_params.hpp — everything a simulator needs, with validation.
//
// Defaults are the project's reference satellite: a 3U CubeSat (J = diag(0.03, 0.03, 0.006) kg m²)
// on a 500 km circular equatorial orbit, gravity gradient on, the other torques off, 10 Hz steps.
#pragma once

#include "attsim/core/finite.hpp"
#include "attsim/core/status.hpp"
#include "attsim/core/types.hpp"
#include "attsim/field/dipole_field.hpp"
#include "attsim/orbit/circular_orbit.hpp"
#include "attsim/torques/aerodynamic_drag.hpp"
#include "attsim/torques/gravity_gradient.hpp"
#include "attsim/torques/induced_magnetization.hpp"
#include "attsim/torques/permanent_dipole.hpp"

namespace attsim {

template <typename T> struct SimulatorParams {
  Vec3<T> inertia = Vec3<T>(T(0.03), T(0.03), T(0.006));  //!< [kg m^2] principal moments A, B, C
  CircularOrbit<T> orbit;                                //!< circular orbit
  DipoleFieldParams<T> field;                            //!< geomagnetic dipole
  GravityGradient<T> gravity_gradient;                   //!< gravity-gradient torque (on)
  PermanentDipole<T> magnet;                             //!< permanent magnet (off)
  InducedMagnetization<T> shell;                         //!< induced magnetization (off)
  AerodynamicDrag<T> aero;                               //!< drag at a centre of pressure (off)
  Vec4<T> q_OB = Vec4<T>(T(1), T(0), T(0), T(0));        //!< [-] initial attitude (normalised at init)
  Vec3<T> omega_BN_B = Vec3<T>::Zero();                  //!< [rad/s] initial absolute rate, body axes
  T dt = T(0.1);                                         //!< [s] fixed step
  T t0 = T(0);                                           //!< [s] initial time
};

/// Checks every parameter; the first problem found is returned (order: finiteness, inertia, time,
/// orbit, field, torques, initial state).
template <typename T> inline Status validate(const SimulatorParams<T>& p) noexcept {
  if (!all_finite(p.inertia) || !all_finite(p.q_OB) || !all_finite(p.omega_BN_B) || !is_finite(p.t0))
    return Status::non_finite_parameter;
  const T A = p.inertia(0), B = p.inertia(1), C = p.inertia(2);
  if (!(A > T(0)) || !(B > T(0)) || !(C > T(0))) return Status::non_positive_inertia;
  // Equality is a flat body; a few ulps of slack keep such bodies valid after rounding.
  const T slack = T(1) - T(4) * Eigen::NumTraits<T>::epsilon();
  if (A + B < C * slack || B + C < A * slack || C + A < B * slack) return Status::inertia_triangle_violated;
  if (!is_finite(p.dt) || !(p.dt > T(0))) return Status::invalid_time_step;
  Status s = p.orbit.validate();
  if (s != Status::ok) return s;
  if ((s = p.field.validate()) != Status::ok) return s;
  // The field's scale B_e (R_ref/R)³ overflows when R_ref / R is huge although both are finite.
  if (!is_finite(DipoleField<T>(p.field, p.orbit.radius, p.orbit.inclination).magnitude_scale()))
    return Status::non_finite_parameter;
  if ((s = p.gravity_gradient.validate()) != Status::ok) return s;
  if ((s = p.magnet.validate()) != Status::ok) return s;
  if ((s = p.shell.validate()) != Status::ok) return s;
  if ((s = p.aero.validate()) != Status::ok) return s;
  // Any non-zero finite quaternion can be normalised once scaled by its largest component.
  if (!(p.q_OB.cwiseAbs().maxCoeff() > T(0))) return Status::invalid_initial_quaternion;
  return Status::ok;
}

}  // namespace attsim
