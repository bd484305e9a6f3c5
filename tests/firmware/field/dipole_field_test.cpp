// dipole_field_test.cpp — the centred dipole in orbital axes (docs/model.md §4) against the inertial dipole.
#include <cmath>

#include "attsim/field/dipole_field.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Vec3;

namespace {
// Field of a dipole m = −(4π/μ0) B_e R_ref³ N3 at position r (inertial axes), written independently:
// B = (μ0 / 4π r³) (3 (m·r̂) r̂ − m) = −B_e (R_ref/r)³ (3 (N3·r̂) r̂ − N3).
Vec3<double> dipole_inertial(double Be, double Rref, const Vec3<double>& r) {
  const double rn = r.norm();
  const Vec3<double> rh = r / rn, n3(0, 0, 1);
  return -Be * std::pow(Rref / rn, 3) * (3.0 * n3.dot(rh) * rh - n3);
}
}  // namespace

TEST_GROUP(DipoleField){};

TEST(DipoleField, OrbitalComponentsMatchTheInertialDipoleAlongAnInclinedOrbit) {
  const double Be = 29404.8e-9, Rref = 6371.2e3, R = 7.0e6, inc = 0.9;
  attsim::DipoleFieldParams<double> p;
  const attsim::DipoleField<double> f(p, R, inc);
  for (double u = 0.0; u < 2 * M_PI; u += 0.37) {
    // Orbital axes in N: Z radial, Y orbit normal, X = Y × Z along the velocity.
    const Vec3<double> Z(std::cos(u), std::sin(u) * std::cos(inc), std::sin(u) * std::sin(inc));
    const Vec3<double> Y(0, -std::sin(inc), std::cos(inc));
    const Vec3<double> X = Y.cross(Z);
    const Vec3<double> B_N = dipole_inertial(Be, Rref, R * Z);
    const Vec3<double> B_O = f.orbital(u);
    DOUBLES_EQUAL(X.dot(B_N), B_O(0), 1e-14 * B_N.norm());
    DOUBLES_EQUAL(Y.dot(B_N), B_O(1), 1e-14 * B_N.norm());
    DOUBLES_EQUAL(Z.dot(B_N), B_O(2), 1e-14 * B_N.norm());
  }
}

TEST(DipoleField, EquatorialFieldIsConstantAlongTheOrbitNormal) {
  attsim::DipoleFieldParams<double> p;
  const attsim::DipoleField<double> f(p, 6878137.0, 0.0);
  CHECK(f.constant_in_orbit_frame());
  const Vec3<double> B = f.orbital(1.3);
  DOUBLES_EQUAL(0.0, B(0), 0.0);
  DOUBLES_EQUAL(29404.8e-9 * std::pow(6371.2e3 / 6878137.0, 3), B(1), 1e-14 * B(1));
  DOUBLES_EQUAL(0.0, B(2), 0.0);
  // Retrograde equatorial: constant too, pointing along −Y.
  const attsim::DipoleField<double> r(p, 6878137.0, M_PI);
  CHECK(r.constant_in_orbit_frame());
  CHECK(r.orbital(0.4)(1) < 0.0);
}

TEST(DipoleField, RejectsANonPositiveReferenceRadius) {
  attsim::DipoleFieldParams<double> p;
  p.reference_radius = 0.0;
  CHECK(p.validate() == attsim::Status::non_positive_field_radius);
  p.reference_radius = 1.0;
  p.equatorial = static_cast<double>(INFINITY);
  CHECK(p.validate() == attsim::Status::non_finite_parameter);
}

TEST(DipoleField, ArgumentOfLatitudeIsReducedWithoutLosingAccuracy) {
  attsim::DipoleFieldParams<double> p;
  const attsim::DipoleField<double> f(p, 7.0e6, 0.9);
  for (double u : {0.3, -2.0, 3.1}) {
    for (double turns : {1.0, 37.0, -200.0, 5000.0}) {
      const double u_wound = u + turns * 2.0 * M_PI;  // itself rounded to an ulp of |u_wound|
      const Vec3<double> a = f.orbital(u), b = f.orbital(u_wound);
      DOUBLES_EQUAL(0.0, (a - b).norm() / a.norm(), 4e-16 * (1.0 + std::fabs(u_wound)));
    }
    DOUBLES_EQUAL(u, attsim::reduce_angle(u + 3.0 * 2.0 * M_PI), 1e-14);
    const float uf = static_cast<float>(u);
    DOUBLES_EQUAL(static_cast<double>(uf), static_cast<double>(attsim::reduce_angle(uf + 6.0f * 6.2831853f)), 1e-5);
  }
}
