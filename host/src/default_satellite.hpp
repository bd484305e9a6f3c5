// default_satellite.hpp — the built-in reference satellite of the scenario contract (docs/model.md §Defaults).
//
// A 3U CubeSat on a 500 km circular equatorial orbit with a 0.3 A m² magnet and a permeable shell along
// body z, gravity gradient, and drag 1 µN acting 2 cm ahead of the centre of mass; initial pitch, yaw,
// roll (10°, 5°, −3°), at rest in the orbital frame; 10 Hz steps.
#pragma once

#include "attsim/math/angles.hpp"
#include "attsim/math/quaternion.hpp"
#include "attsim/sim/simulator_params.hpp"

namespace attsim::host {

/// The default satellite's simulator parameters in scalar T.
template <typename T> SimulatorParams<T> default_satellite() {
  SimulatorParams<T> p;
  p.inertia = Vec3<T>(T(0.03), T(0.03), T(0.006));
  p.orbit.radius = Constants<T>::earth_radius + T(500e3);
  p.orbit.inclination = T(0);
  p.orbit.arg_latitude0 = T(0);
  p.gravity_gradient.enabled = true;
  p.magnet.enabled = true;
  p.magnet.m_B = Vec3<T>(T(0), T(0), T(0.3));
  make_shell<T>(T(2.0e2), Vec3<T>(T(0), T(0), T(1)), p.shell);
  p.aero.enabled = true;
  p.aero.force = T(1.0e-6);
  p.aero.r_cp_B = Vec3<T>(T(0.02), T(0), T(0));
  const T deg = Constants<T>::pi / T(180);
  const Mat3<T> C_OB = dcm_from_angles<T>(Vec3<T>(T(10) * deg, T(5) * deg, T(-3) * deg));
  p.q_OB = quaternion_from_dcm<T>(C_OB);
  // At rest in O: omega_BN_B = ω0 Ŷ_B, Ŷ_B the second row of C_OB.
  p.omega_BN_B = p.orbit.rate() * C_OB.row(1).transpose();
  p.dt = T(0.1);
  return p;
}

}  // namespace attsim::host
