// aerodynamic_drag_test.cpp — M = r_cp × (−Q X̂_B) (docs/model.md §4.2) from the force itself: the drag
// force written in orbital axes (−Q along X) and turned into body axes by a DCM built here from pitch, yaw
// and roll, and the work of the force's potential energy under small rotations of the body.
#include <cmath>

#include "attsim/torques/aerodynamic_drag.hpp"
#include "support/torque_fixture.hpp"
#include "support/virtual_work.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Mat3;
using attsim::Vec3;
using attsim::Vec4;

namespace {

// Active rotations about the orbital axes and their quaternions (docs/model.md §1: C_OB = R_Y(α) R_Z(β) R_X(γ)).
Mat3<double> rotation_x(double g) {
  Mat3<double> R;
  R << 1, 0, 0, 0, std::cos(g), -std::sin(g), 0, std::sin(g), std::cos(g);
  return R;
}
Mat3<double> rotation_y(double a) {
  Mat3<double> R;
  R << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return R;
}
Mat3<double> rotation_z(double b) {
  Mat3<double> R;
  R << std::cos(b), -std::sin(b), 0, std::sin(b), std::cos(b), 0, 0, 0, 1;
  return R;
}
Vec4<double> turn(int axis, double angle) {
  Vec4<double> q(std::cos(0.5 * angle), 0, 0, 0);
  q(1 + axis) = std::sin(0.5 * angle);
  return q;
}

template <typename T> void check_against_the_force_in_orbital_axes(std::uint64_t seed) {
  attsim::test::Random rng(seed);
  for (int n = 0; n < attsim::test::kSamples; ++n) {
    attsim::AerodynamicDrag<T> aero;
    aero.enabled = true;
    aero.force = static_cast<T>(rng.uniform(1e-7, 1e-5));
    aero.r_cp_B = rng.vector(0.05).cast<T>();
    const double alpha = rng.uniform(-M_PI, M_PI), beta = rng.uniform(-0.5 * M_PI, 0.5 * M_PI), gamma = rng.uniform(-M_PI, M_PI);
    const Mat3<double> C_OB = rotation_y(alpha) * rotation_z(beta) * rotation_x(gamma);
    const Vec4<double> q = attsim::test::hamilton(attsim::test::hamilton(turn(1, alpha), turn(2, beta)), turn(0, gamma));
    const auto c = attsim::test::make_context<T>(q, Vec3<double>(0.03, 0.03, 0.006), attsim::test::kOmega0, Vec3<double>::Zero());
    const double Q = static_cast<double>(aero.force);
    const Vec3<double> F_O(-Q, 0.0, 0.0);  // opposite to the orbital velocity X
    const Vec3<double> F_B = C_OB.transpose() * F_O;
    const Vec3<double> expected = aero.r_cp_B.template cast<double>().cross(F_B);
    const double scale = Q * 0.05;
    DOUBLES_EQUAL(0.0, (aero.torque(c).template cast<double>() - expected).norm() / scale,
                  attsim::test::relative_tolerance<T>());
  }
}

template <typename T> void check_against_virtual_work(std::uint64_t seed) {
  attsim::test::Random rng(seed);
  for (int n = 0; n < attsim::test::kSamples; ++n) {
    attsim::AerodynamicDrag<T> aero;
    aero.enabled = true;
    aero.force = static_cast<T>(rng.uniform(1e-7, 1e-5));
    aero.r_cp_B = rng.vector(0.05).cast<T>();
    const Vec4<double> q = rng.unit_quaternion();
    const auto c = attsim::test::make_context<T>(q, Vec3<double>(0.03, 0.03, 0.006), attsim::test::kOmega0, Vec3<double>::Zero());
    const double Q = static_cast<double>(aero.force);
    const Vec3<double> r_cp = aero.r_cp_B.template cast<double>();
    // A constant force F_O = −Q X applied at the point p_O = C_OB r_cp has the energy U = −F_O · p_O.
    const auto energy = [&](const Vec4<double>& qq) { return Q * attsim::test::rotate(qq, r_cp)(0); };
    const Vec3<double> expected = attsim::test::torque_from_energy(q, energy, 1e-4);
    const double scale = Q * 0.05;
    DOUBLES_EQUAL(0.0, (aero.torque(c).template cast<double>() - expected).norm() / scale,
                  sizeof(T) == sizeof(double) ? 1e-8 : attsim::test::relative_tolerance<T>());
    // The model's potential (its term of the Jacobi integral, [SG] eq. 4) is that energy.
    DOUBLES_EQUAL(0.0, (static_cast<double>(aero.potential(c)) - energy(q)) / scale,
                  attsim::test::relative_tolerance<T>());
  }
}

}  // namespace

TEST_GROUP(AerodynamicDrag){};

TEST(AerodynamicDrag, DoubleIsTheMomentOfTheDragForceTurnedFromOrbitalAxes) { check_against_the_force_in_orbital_axes<double>(31); }

TEST(AerodynamicDrag, FloatIsTheMomentOfTheDragForceTurnedFromOrbitalAxes) { check_against_the_force_in_orbital_axes<float>(32); }

TEST(AerodynamicDrag, DoubleDoesTheWorkOfTheForcesPotentialUnderSmallRotations) { check_against_virtual_work<double>(33); }

TEST(AerodynamicDrag, FloatDoesTheWorkOfTheForcesPotentialUnderSmallRotations) { check_against_virtual_work<float>(34); }

TEST(AerodynamicDrag, PressureCentreBehindTheMassCentreIsWeathervaneStable) {
  // Centre of pressure 2 cm behind along body x (r_cp = −0.02 x̂), body yawed by +0.1 rad about Z:
  // the drag torque turns it back (negative about body z near this attitude).
  const double th = 0.1;
  const attsim::Vec4<double> q(std::cos(th / 2), 0, 0, std::sin(th / 2));  // rotation about body/orbital Z
  const auto c = attsim::test::make_context<double>(q, Vec3<double>(0.03, 0.03, 0.006), 1e-3, Vec3<double>::Zero());
  attsim::AerodynamicDrag<double> aero;
  aero.enabled = true;
  aero.force = 1e-6;
  aero.r_cp_B = Vec3<double>(-0.02, 0, 0);
  CHECK(aero.torque(c)(2) < 0.0);
}

TEST(AerodynamicDrag, RejectsANegativeForce) {
  attsim::AerodynamicDrag<double> aero;
  aero.force = -1e-9;
  CHECK(aero.validate() == attsim::Status::negative_drag_force);
  aero.force = 1e-6;
  aero.r_cp_B(1) = static_cast<double>(NAN);
  CHECK(aero.validate() == attsim::Status::non_finite_parameter);
}
