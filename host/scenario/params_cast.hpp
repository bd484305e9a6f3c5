// params_cast.hpp — simulator parameters converted between scalars (a float run of a double scenario).
//
// Every field is rounded once from the source scalar; nothing is recomputed, so a float run sees the
// nearest floats to the scenario's double values. A finite value beyond the target's range becomes
// ±infinity (which the firmware's validation then rejects): a plain static_cast would be undefined
// behaviour there, and GCC at -O3 does fold such a float round trip away.
#pragma once

#include <limits>

#include "attsim/sim/simulator_params.hpp"
#include "attsim/torques/eddy_current_damping.hpp"
#include "attsim/torques/hysteresis_rods.hpp"

namespace attsim::host {

/// x converted to To; beyond To's finite range, ±infinity.
template <typename To, typename From> To scalar_cast(From x) noexcept {
  if constexpr (std::numeric_limits<To>::max_exponent < std::numeric_limits<From>::max_exponent) {
    const From top = static_cast<From>(std::numeric_limits<To>::max());
    if (x > top) return std::numeric_limits<To>::infinity();
    if (x < -top) return -std::numeric_limits<To>::infinity();
  }
  return static_cast<To>(x);
}

/// p with every number converted to To.
template <typename To, typename From> SimulatorParams<To> params_cast(const SimulatorParams<From>& p) {
  SimulatorParams<To> q;
  q.inertia = p.inertia.unaryExpr(&scalar_cast<To, From>);
  q.orbit.radius = scalar_cast<To>(p.orbit.radius);
  q.orbit.inclination = scalar_cast<To>(p.orbit.inclination);
  q.orbit.arg_latitude0 = scalar_cast<To>(p.orbit.arg_latitude0);
  q.orbit.mu = scalar_cast<To>(p.orbit.mu);
  q.field.equatorial = scalar_cast<To>(p.field.equatorial);
  q.field.reference_radius = scalar_cast<To>(p.field.reference_radius);
  q.gravity_gradient.enabled = p.gravity_gradient.enabled;
  q.magnet.enabled = p.magnet.enabled;
  q.magnet.m_B = p.magnet.m_B.unaryExpr(&scalar_cast<To, From>);
  q.shell.enabled = p.shell.enabled;
  q.shell.K = p.shell.K.unaryExpr(&scalar_cast<To, From>);
  q.aero.enabled = p.aero.enabled;
  q.aero.force = scalar_cast<To>(p.aero.force);
  q.aero.r_cp_B = p.aero.r_cp_B.unaryExpr(&scalar_cast<To, From>);
  q.q_OB = p.q_OB.unaryExpr(&scalar_cast<To, From>);
  q.omega_BN_B = p.omega_BN_B.unaryExpr(&scalar_cast<To, From>);
  q.dt = scalar_cast<To>(p.dt);
  q.t0 = scalar_cast<To>(p.t0);
  return q;
}

/// Hysteresis rods with every number converted to To.
template <typename To, typename From, int N> HysteresisRods<To, N> rods_cast(const HysteresisRods<From, N>& r) {
  HysteresisRods<To, N> q;
  q.enabled = r.enabled;
  q.count = r.count;
  for (int i = 0; i < N; ++i) {
    const HysteresisRod<From>& a = r.rods[i];
    HysteresisRod<To>& b = q.rods[i];
    b.axis_B = a.axis_B.unaryExpr(&scalar_cast<To, From>);
    b.volume = scalar_cast<To>(a.volume);
    b.coercivity = scalar_cast<To>(a.coercivity);
    b.remanence = scalar_cast<To>(a.remanence);
    b.saturation = scalar_cast<To>(a.saturation);
    b.has_initial_flux_density = a.has_initial_flux_density;
    b.initial_flux_density = scalar_cast<To>(a.initial_flux_density);
  }
  return q;
}

/// Eddy-current damping with its tensor converted to To.
template <typename To, typename From> EddyCurrentDamping<To> eddy_cast(const EddyCurrentDamping<From>& e) {
  EddyCurrentDamping<To> q;
  q.enabled = e.enabled;
  q.M = e.M.unaryExpr(&scalar_cast<To, From>);
  return q;
}

}  // namespace attsim::host
