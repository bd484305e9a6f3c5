// params_cast.hpp — simulator parameters converted between scalars (a float run of a double scenario).
//
// Every field is rounded once from the source scalar; nothing is recomputed, so a float run sees the
// nearest floats to the scenario's double values. A finite value beyond the target's range becomes
// ±infinity (which the firmware's validation then rejects): a plain static_cast would be undefined
// behaviour there, and GCC at -O3 does fold such a float round trip away.
#pragma once

#include <limits>

#include "attsim/sim/simulator_params.hpp"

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

}  // namespace attsim::host
