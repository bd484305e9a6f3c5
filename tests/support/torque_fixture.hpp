// torque_fixture.hpp — random evaluation contexts for the torque suites, in double and float.
//
// A torque test draws an attitude, builds the firmware's TorqueContext from it, and compares the
// model's torque with a value the test constructs in its own way (a paper's component formula, a sum
// over point masses, forces on a current loop, the work of an energy under small rotations).
#pragma once

#include "attsim/dynamics/torque_context.hpp"
#include "attsim/math/quaternion.hpp"
#include "support/random_attitude.hpp"

namespace attsim::test {

constexpr int kSamples = 300;        //!< random attitudes per torque test
constexpr double kOmega0 = 1.1e-3;   //!< [rad/s] a LEO orbital rate

/// Context at attitude q with inertia J, orbital rate w0 and orbital-axes field B_O, in scalar T.
template <typename T>
TorqueContext<T> make_context(const Vec4<double>& q, const Vec3<double>& J, double w0, const Vec3<double>& B_O) {
  TorqueContext<T> c;
  c.C_OB = dcm_from_quaternion<T>(q.cast<T>());
  c.X_B = c.C_OB.row(0).transpose();
  c.Y_B = c.C_OB.row(1).transpose();
  c.Z_B = c.C_OB.row(2).transpose();
  c.B_B = c.C_OB.transpose() * B_O.cast<T>();
  c.inertia = J.cast<T>();
  c.omega0 = static_cast<T>(w0);
  c.t = T(0);
  return c;
}

/// The direction cosines a_ij (rows X, Y, Z; columns x, y, z) the context was built from, in double.
template <typename T> Mat3<double> direction_cosines(const TorqueContext<T>& c) { return c.C_OB.template cast<double>(); }

/// Relative tolerance of the torque comparisons: double to 1e-12, float to 1e-5.
template <typename T> constexpr double relative_tolerance() { return sizeof(T) == sizeof(double) ? 1e-12 : 1e-5; }

}  // namespace attsim::test
