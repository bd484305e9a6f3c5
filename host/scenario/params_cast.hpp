// params_cast.hpp — simulator parameters converted between scalars (a float run of a double scenario).
//
// Every field is rounded once from the source scalar; nothing is recomputed, so a float run sees the
// nearest floats to the scenario's double values.
#pragma once

#include "attsim/sim/simulator_params.hpp"

namespace attsim::host {

/// p with every number converted to To.
template <typename To, typename From> SimulatorParams<To> params_cast(const SimulatorParams<From>& p) {
  SimulatorParams<To> q;
  q.inertia = p.inertia.template cast<To>();
  q.orbit.radius = static_cast<To>(p.orbit.radius);
  q.orbit.inclination = static_cast<To>(p.orbit.inclination);
  q.orbit.arg_latitude0 = static_cast<To>(p.orbit.arg_latitude0);
  q.orbit.mu = static_cast<To>(p.orbit.mu);
  q.field.equatorial = static_cast<To>(p.field.equatorial);
  q.field.reference_radius = static_cast<To>(p.field.reference_radius);
  q.gravity_gradient.enabled = p.gravity_gradient.enabled;
  q.magnet.enabled = p.magnet.enabled;
  q.magnet.m_B = p.magnet.m_B.template cast<To>();
  q.shell.enabled = p.shell.enabled;
  q.shell.K = p.shell.K.template cast<To>();
  q.aero.enabled = p.aero.enabled;
  q.aero.force = static_cast<To>(p.aero.force);
  q.aero.r_cp_B = p.aero.r_cp_B.template cast<To>();
  q.q_OB = p.q_OB.template cast<To>();
  q.omega_BN_B = p.omega_BN_B.template cast<To>();
  q.dt = static_cast<To>(p.dt);
  q.t0 = static_cast<To>(p.t0);
  return q;
}

}  // namespace attsim::host
