// plain_model.hpp — the same model written the straightforward way, as a comparison for the benchmarks.
//
// What a first implementation usually looks like: Eigen's own Quaternion and Matrix3 (default,
// aligned types), each torque a free-standing function that builds what it needs from the quaternion
// itself (normalising it and forming its rotation matrix, evaluating the field with its own sin/cos),
// Euler's equations with a division per axis, and a textbook RK4 with four named stage vectors.
// Same equations, frames and units as the firmware (docs/model.md §2–§4; q_OB Hamilton scalar first,
// state (q_OB, omega_BN_B)); it calls none of the firmware's dynamics or torque code.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "attsim/sim/simulator_params.hpp"

namespace attsim::host::bench {

template <typename T> class PlainModel {
 public:
  using Vector3 = Eigen::Matrix<T, 3, 1>;  //!< 3-vector
  using Matrix3 = Eigen::Matrix<T, 3, 3>;  //!< 3x3 matrix
  using State = Eigen::Matrix<T, 7, 1>;    //!< (q_OB w x y z, omega_BN_B [rad/s])

  /// Copies the parameters of p (already validated by the firmware's init).
  explicit PlainModel(const SimulatorParams<T>& p) : p_(p) {
    omega0_ = p.orbit.rate();
    const T ratio = p.field.reference_radius / p.orbit.radius;
    b0_ = p.field.equatorial * ratio * ratio * ratio;
    x_ << p.q_OB / p.q_OB.norm(), p.omega_BN_B;
    t_ = p.t0;
  }

  /// One RK4 step of dt, quaternion renormalised afterwards.
  void step() {
    const T dt = p_.dt;
    const State k1 = rhs(x_, t_);
    const State k2 = rhs(x_ + dt / T(2) * k1, t_ + dt / T(2));
    const State k3 = rhs(x_ + dt / T(2) * k2, t_ + dt / T(2));
    const State k4 = rhs(x_ + dt * k3, t_ + dt);
    x_ = x_ + dt / T(6) * (k1 + T(2) * k2 + T(2) * k3 + k4);
    x_.template head<4>().normalize();
    ++ticks_;
    t_ = p_.t0 + T(ticks_) * dt;
  }

  const State& state() const { return x_; }  //!< current (q_OB, omega_BN_B)

 private:
  static Eigen::Quaternion<T> attitude(const State& x) { return Eigen::Quaternion<T>(x(0), x(1), x(2), x(3)); }

  /// C_OB (v_O = C_OB v_B) of the stage quaternion, normalised first.
  static Matrix3 dcm(const State& x) { return attitude(x).normalized().toRotationMatrix(); }

  /// Field in body axes [T] at time t.
  Vector3 field_body(const State& x, T t) const {
    const T u = p_.orbit.arg_latitude0 + omega0_ * t;
    const T si = std::sin(p_.orbit.inclination), ci = std::cos(p_.orbit.inclination);
    const Vector3 B_O(b0_ * si * std::cos(u), b0_ * ci, T(-2) * b0_ * si * std::sin(u));
    return dcm(x).transpose() * B_O;
  }

  Vector3 gravity_gradient(const State& x) const {
    const Vector3 z = dcm(x).row(2).transpose();
    const Vector3 Jz = p_.inertia.cwiseProduct(z);
    return T(3) * omega0_ * omega0_ * z.cross(Jz);
  }

  Vector3 magnet(const State& x, T t) const { return p_.magnet.m_B.cross(field_body(x, t)); }

  Vector3 shell(const State& x, T t) const {
    const Vector3 B = field_body(x, t);
    const Matrix3 K = p_.shell.K;
    return (K * B).cross(B);
  }

  Vector3 aero(const State& x) const {
    const Vector3 X = dcm(x).row(0).transpose();
    return p_.aero.r_cp_B.cross(-p_.aero.force * X);
  }

  State rhs(const State& x, T t) const {
    const Vector3 w = x.template tail<3>();
    Vector3 M = Vector3::Zero();
    if (p_.gravity_gradient.enabled) M += gravity_gradient(x);
    if (p_.magnet.enabled) M += magnet(x, t);
    if (p_.shell.enabled) M += shell(x, t);
    if (p_.aero.enabled) M += aero(x);
    const Vector3 Y = dcm(x).row(1).transpose();
    const Vector3 w_rel = w - omega0_ * Y;
    const Eigen::Quaternion<T> q_dot_half = attitude(x) * Eigen::Quaternion<T>(T(0), w_rel(0), w_rel(1), w_rel(2));
    State dxdt;
    dxdt(0) = q_dot_half.w() / T(2);
    dxdt.template segment<3>(1) = q_dot_half.vec() / T(2);
    const Vector3 Jw = p_.inertia.cwiseProduct(w);
    const Vector3 w_dot = (M - w.cross(Jw)).cwiseQuotient(Vector3(p_.inertia));
    dxdt.template tail<3>() = w_dot;
    return dxdt;
  }

  SimulatorParams<T> p_;   //!< parameters as given
  T omega0_ = T(0);        //!< [rad/s] orbital rate
  T b0_ = T(0);            //!< [T] B_e (R_ref / R)³
  State x_;                //!< current state
  T t_ = T(0);             //!< [s] current time
  unsigned long ticks_ = 0;  //!< steps taken
};

}  // namespace attsim::host::bench
