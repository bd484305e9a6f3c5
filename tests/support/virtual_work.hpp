// virtual_work.hpp — the torque implied by a potential energy, from small finite rotations of the body.
//
// Turning the body through the angle h about its own unit axis e (q_OB → q_OB ⊗ (cos h/2, sin h/2 e))
// changes a potential energy U by −M·e h to first order: the torque M does the work M·e h. The central
// difference M·e ≈ −(U(+h) − U(−h)) / 2h is exact to order h². The rotations here are written out from
// the quaternion product, independently of the firmware's quaternion and DCM code.
#pragma once

#include <cmath>

#include "attsim/core/types.hpp"

namespace attsim::test {

/// Hamilton product a ⊗ b, scalar first.
inline Vec4<double> hamilton(const Vec4<double>& a, const Vec4<double>& b) {
  return Vec4<double>(a(0) * b(0) - a(1) * b(1) - a(2) * b(2) - a(3) * b(3),
                      a(0) * b(1) + a(1) * b(0) + a(2) * b(3) - a(3) * b(2),
                      a(0) * b(2) - a(1) * b(3) + a(2) * b(0) + a(3) * b(1),
                      a(0) * b(3) + a(1) * b(2) - a(2) * b(1) + a(3) * b(0));
}

/// q ⊗ (0, v) ⊗ q* for a unit quaternion q: body components v into orbital components.
inline Vec3<double> rotate(const Vec4<double>& q, const Vec3<double>& v) {
  const Vec4<double> qc(q(0), -q(1), -q(2), -q(3));
  const Vec4<double> r = hamilton(hamilton(q, Vec4<double>(0.0, v(0), v(1), v(2))), qc);
  return Vec3<double>(r(1), r(2), r(3));
}

/// −∂U/∂θ about each body axis at q_OB by central differences of step h [rad]; U maps a unit q_OB to [J].
template <typename Energy> Vec3<double> torque_from_energy(const Vec4<double>& q_OB, Energy U, double h) {
  Vec3<double> M;
  for (int j = 0; j < 3; ++j) {
    Vec4<double> turn_plus(std::cos(0.5 * h), 0.0, 0.0, 0.0), turn_minus = turn_plus;
    turn_plus(1 + j) = std::sin(0.5 * h);
    turn_minus(1 + j) = -std::sin(0.5 * h);
    M(j) = -(U(hamilton(q_OB, turn_plus)) - U(hamilton(q_OB, turn_minus))) / (2.0 * h);
  }
  return M;
}

}  // namespace attsim::test
