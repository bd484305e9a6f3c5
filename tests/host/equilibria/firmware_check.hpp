// firmware_check.hpp — the firmware's own right-hand side at an attitude at rest in the orbital frame.
//
// Used to show that what the finder reports is a fixed point of attsim::Simulator<double>::dynamics():
// the relative rate, q̇_OB and J ω̇ (the net torque in Euler's equations) all vanish there.
#pragma once

#include <Eigen/Core>

#include "attsim/math/quaternion.hpp"
#include "attsim/sim/simulator.hpp"

namespace attsim::test {

struct FirmwareResidual {
  double relative_rate = 0.0;  //!< [rad/s] |omega_BO_B|
  double q_dot = 0.0;          //!< [1/s] |dq_OB/dt|
  double net_torque = 0.0;     //!< [N m] |J dω/dt| = |M − ω × J ω|
  bool init_ok = false;        //!< the simulator accepted the state
};

/// The firmware's derivative at C_OB with ω_rel = 0, at t = 0, for parameters p.
inline FirmwareResidual firmware_residual(const SimulatorParams<double>& p, const Eigen::Matrix3d& C_OB) {
  SimulatorParams<double> q = p;
  const Mat3<double> C = C_OB;
  q.q_OB = quaternion_from_dcm<double>(C);
  q.omega_BN_B = p.orbit.rate() * C.row(1).transpose();
  q.t0 = 0.0;
  Simulator<double> sim;
  FirmwareResidual r;
  r.init_ok = sim.init(q) == Status::ok;
  if (!r.init_ok) return r;
  StateVector<double> dx;
  sim.dynamics()(sim.state(), dx, sim.time());
  r.relative_rate = sim.omega_BO_B().norm();
  r.q_dot = dx.head<4>().norm();
  r.net_torque = p.inertia.cwiseProduct(Vec3<double>(dx.tail<3>())).norm();
  return r;
}

}  // namespace attsim::test
