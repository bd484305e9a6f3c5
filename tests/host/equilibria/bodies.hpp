// bodies.hpp — the satellites the equilibria suites build their cases from.
#pragma once

#include "attsim/sim/simulator_params.hpp"

namespace attsim::test {

/// Principal moments (A, B, C) [kg m^2] on a 500 km circular orbit, gravity gradient the only torque
/// (SimulatorParams' defaults otherwise).
inline SimulatorParams<double> gravity_gradient_body(double A, double B, double C) {
  SimulatorParams<double> p;
  p.inertia = Vec3<double>(A, B, C);
  p.orbit.radius = 6378137.0 + 500e3;
  return p;
}

}  // namespace attsim::test
