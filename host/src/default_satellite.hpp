// default_satellite.hpp — the built-in default satellite (the scenario example of docs/contracts.md), in one place.
//
// A 3U CubeSat on a 500 km circular equatorial orbit with a 0.3 A m² magnet and a permeable shell along
// body z, gravity gradient, and drag 1 µN acting 2 cm ahead of the centre of mass; initial pitch, yaw,
// roll (10°, 5°, −3°), at rest in the orbital frame; 10 Hz steps for 10 orbits.
// The values below are the single source: default_satellite<T>() builds simulator parameters from them,
// and the scenario library's default scenario (and `attsim scenario --print-default`) prints them.
#pragma once

#include "attsim/core/constants.hpp"
#include "attsim/math/angles.hpp"
#include "attsim/math/quaternion.hpp"
#include "attsim/sim/simulator_params.hpp"

namespace attsim::host {

/// The default scenario's values, in the units of the scenario file (contract 1).
struct DefaultSatellite {
  static constexpr double inertia[3] = {0.03, 0.03, 0.006};       //!< [kg m^2] A, B, C
  static constexpr double altitude = 500e3;                        //!< [m] above 6378137 m
  static constexpr double inclination_deg = 0.0;                   //!< [deg]
  static constexpr double arg_latitude_deg = 0.0;                  //!< [deg] u at t = 0
  static constexpr double magnet_dipole[3] = {0.0, 0.0, 0.3};      //!< [A m^2] body axes
  static constexpr double shell_k = 2.0e2;                         //!< [A m^2 / T]
  static constexpr double shell_axis[3] = {0.0, 0.0, 1.0};         //!< [-] body axes
  static constexpr double aero_force = 1.0e-6;                     //!< [N] Q
  static constexpr double aero_center_of_pressure[3] = {0.02, 0.0, 0.0};  //!< [m] body axes
  static constexpr double angles_deg[3] = {10.0, 5.0, -3.0};       //!< [deg] pitch, yaw, roll
  static constexpr double rate_rel[3] = {0.0, 0.0, 0.0};           //!< [rad/s] omega_BO_B
  static constexpr double step = 0.1;                              //!< [s]
  static constexpr double duration = 56700.0;                      //!< [s] about 10 orbits
  static constexpr double output_every = 10.0;                     //!< [s]
};

/// The default satellite's simulator parameters in scalar T (computed in T from the values above).
template <typename T> SimulatorParams<T> default_satellite() {
  using D = DefaultSatellite;
  SimulatorParams<T> p;
  p.inertia = Vec3<T>(T(D::inertia[0]), T(D::inertia[1]), T(D::inertia[2]));
  p.orbit.radius = Constants<T>::earth_radius + T(D::altitude);
  const T deg = Constants<T>::pi / T(180);
  p.orbit.inclination = T(D::inclination_deg) * deg;
  p.orbit.arg_latitude0 = T(D::arg_latitude_deg) * deg;
  p.gravity_gradient.enabled = true;
  p.magnet.enabled = true;
  p.magnet.m_B = Vec3<T>(T(D::magnet_dipole[0]), T(D::magnet_dipole[1]), T(D::magnet_dipole[2]));
  make_shell<T>(T(D::shell_k), Vec3<T>(T(D::shell_axis[0]), T(D::shell_axis[1]), T(D::shell_axis[2])), p.shell);
  p.aero.enabled = true;
  p.aero.force = T(D::aero_force);
  p.aero.r_cp_B = Vec3<T>(T(D::aero_center_of_pressure[0]), T(D::aero_center_of_pressure[1]),
                          T(D::aero_center_of_pressure[2]));
  const Mat3<T> C_OB = dcm_from_angles<T>(
      Vec3<T>(T(D::angles_deg[0]) * deg, T(D::angles_deg[1]) * deg, T(D::angles_deg[2]) * deg));
  p.q_OB = quaternion_from_dcm<T>(C_OB);
  // omega_BN_B = omega_BO_B + ω0 Ŷ_B, Ŷ_B the second row of C_OB.
  p.omega_BN_B = Vec3<T>(T(D::rate_rel[0]), T(D::rate_rel[1]), T(D::rate_rel[2])) +
                 p.orbit.rate() * Vec3<T>(C_OB.row(1).transpose());
  p.dt = T(D::step);
  return p;
}

}  // namespace attsim::host
