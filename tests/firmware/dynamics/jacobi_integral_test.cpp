// jacobi_integral_test.cpp — E of docs/model.md §5 written out in a_ij, and each torque as minus the
// gradient of its own potential term (so a torque and its potential cannot disagree in sign).
#include <cmath>

#include "attsim/dynamics/jacobi_integral.hpp"
#include "attsim/dynamics/torque_set.hpp"
#include "attsim/torques/aerodynamic_drag.hpp"
#include "attsim/torques/gravity_gradient.hpp"
#include "attsim/torques/induced_magnetization.hpp"
#include "attsim/torques/permanent_dipole.hpp"
#include "support/torque_fixture.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Mat3;
using attsim::Vec3;
using attsim::Vec4;

namespace {
using Set = attsim::TorqueSet<double, attsim::GravityGradient<double>, attsim::PermanentDipole<double>,
                              attsim::InducedMagnetization<double>, attsim::AerodynamicDrag<double>>;
using Dynamics = attsim::AttitudeDynamics<double, Set>;

Dynamics all_torques() {
  Dynamics d;
  attsim::CircularOrbit<double> orbit;
  orbit.radius = 6878137.0;
  d.set_orbit(Vec3<double>(0.03, 0.025, 0.006), orbit, attsim::DipoleFieldParams<double>{});
  auto& [gg, magnet, shell, aero] = d.torques.models;
  gg.enabled = true;
  magnet.enabled = true;
  magnet.m_B = Vec3<double>(0.05, -0.02, 0.3);
  attsim::make_shell<double>(200.0, Vec3<double>(0.1, 0.2, 1.0), shell);
  aero.enabled = true;
  aero.force = 1e-6;
  aero.r_cp_B = Vec3<double>(0.02, -0.01, 0.005);
  return d;
}

// Rotation by the small body-axis vector th (first order is all the finite difference needs,
// but the exact Rodrigues form keeps the O(th²) error symmetric).
Mat3<double> rotation(const Vec3<double>& th) {
  return Eigen::AngleAxis<double>(th.norm(), th.normalized()).toRotationMatrix();
}
}  // namespace

TEST_GROUP(JacobiIntegral){};

TEST(JacobiIntegral, EqualsModelSectionFiveWrittenInDirectionCosines) {
  const Dynamics d = all_torques();
  attsim::test::Random rng(61);
  for (int n = 0; n < 100; ++n) {
    attsim::StateVector<double> x;
    x.head<4>() = rng.unit_quaternion();
    x.tail<3>() = rng.vector(0.01);
    const Mat3<double> a = attsim::dcm_from_quaternion<double>(x.head<4>());
    const Vec3<double> J = d.inertia, m = std::get<1>(d.torques.models).m_B;
    const Mat3<double> K = std::get<2>(d.torques.models).K;
    const auto& aero = std::get<3>(d.torques.models);
    const double w0 = d.omega0, B0 = d.field.magnitude_scale();
    Vec3<double> wr, Bb;
    for (int j = 0; j < 3; ++j) {
      wr(j) = x(4 + j) - w0 * a(1, j);  // paper 2 eq. 3: p̄ = p − ω0 a21, ...
      Bb(j) = B0 * a(1, j);             // equatorial: B along Y
    }
    double E = 0.0, magnitude = 0.0;  // magnitude: sum of |terms|, the scale of the rounding error
    auto add = [&](double term) { E += term; magnitude += std::fabs(term); };
    for (int j = 0; j < 3; ++j) {
      add(0.5 * J(j) * wr(j) * wr(j));
      add(1.5 * w0 * w0 * J(j) * a(2, j) * a(2, j));
      add(-0.5 * w0 * w0 * J(j) * a(1, j) * a(1, j));
      add(-m(j) * Bb(j));
      add(aero.force * aero.r_cp_B(j) * a(0, j));
      for (int k = 0; k < 3; ++k) add(-0.5 * Bb(j) * K(j, k) * Bb(k));
    }
    DOUBLES_EQUAL(E, attsim::jacobi_integral(d, x, 0.0), 1e-14 * magnitude);
  }
}

TEST(JacobiIntegral, EachTorqueIsMinusTheGradientOfItsPotential) {
  const Dynamics d = all_torques();
  attsim::test::Random rng(62);
  const double h = 1e-6;
  for (int n = 0; n < 50; ++n) {
    attsim::StateVector<double> x;
    x.head<4>() = rng.unit_quaternion();
    x.tail<3>().setZero();
    const Mat3<double> C = attsim::dcm_from_quaternion<double>(x.head<4>());
    const auto c0 = d.context(x, 0.0);
    Vec3<double> each[Set::size];
    d.torques.contributions(c0, each);
    for (int axis = 0; axis < 3; ++axis) {
      Vec3<double> th = Vec3<double>::Zero();
      th(axis) = h;
      attsim::StateVector<double> xp = x, xm = x;
      xp.head<4>() = attsim::quaternion_from_dcm<double>(C * rotation(th));
      xm.head<4>() = attsim::quaternion_from_dcm<double>(C * rotation(-th));
      const auto cp = d.context(xp, 0.0), cm = d.context(xm, 0.0);
      const double dU[4] = {
          std::get<0>(d.torques.models).potential(cp) - std::get<0>(d.torques.models).potential(cm),
          std::get<1>(d.torques.models).potential(cp) - std::get<1>(d.torques.models).potential(cm),
          std::get<2>(d.torques.models).potential(cp) - std::get<2>(d.torques.models).potential(cm),
          std::get<3>(d.torques.models).potential(cp) - std::get<3>(d.torques.models).potential(cm)};
      for (int t = 0; t < 4; ++t) {
        const double scale = each[t].norm() + 1e-30;
        DOUBLES_EQUAL(-each[t](axis), dU[t] / (2 * h), 1e-7 * scale);
      }
    }
  }
}

TEST(JacobiIntegral, IsUndefinedOnAnInclinedOrbitWithAMagneticTorque) {
  Dynamics d = all_torques();
  CHECK(attsim::jacobi_integral_defined(d));
  d.field = attsim::DipoleField<double>(attsim::DipoleFieldParams<double>{}, 6878137.0, 0.5);
  CHECK_FALSE(attsim::jacobi_integral_defined(d));
  std::get<1>(d.torques.models).enabled = false;
  std::get<2>(d.torques.models).enabled = false;
  CHECK(attsim::jacobi_integral_defined(d));
}
