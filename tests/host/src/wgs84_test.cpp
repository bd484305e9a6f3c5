// wgs84_test.cpp — geodetic positions and local axes against the ellipsoid's own geometry.
#include <cmath>

#include "wgs84.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Vec3;
using attsim::host::Wgs84;

TEST_GROUP(Wgs84){};

TEST(Wgs84, TheEquatorAndThePoleLieOnTheSemiAxes) {
  const Vec3<double> eq = attsim::host::geodetic_to_earth_fixed(0.0, 0.0, 0.0);
  DOUBLES_EQUAL(6378137.0, eq(0), 1e-9);
  DOUBLES_EQUAL(0.0, eq(1), 1e-9);
  const Vec3<double> pole = attsim::host::geodetic_to_earth_fixed(M_PI / 2, 0.3, 1000.0);
  DOUBLES_EQUAL(6378137.0 * (1.0 - 1.0 / 298.257223563) + 1000.0, pole(2), 1e-6);  // b + h
  DOUBLES_EQUAL(0.0, std::hypot(pole(0), pole(1)), 1e-6);
}

TEST(Wgs84, DownIsTheEllipsoidsInwardNormalAndHeightIsAlongIt) {
  const double a = Wgs84::semi_major_axis, b = a * (1.0 - Wgs84::flattening);
  for (double lat = -1.5; lat < 1.6; lat += 0.25) {
    const double lon = 0.7 * lat + 0.2;
    const Vec3<double> p = attsim::host::geodetic_to_earth_fixed(lat, lon, 0.0);
    DOUBLES_EQUAL(1.0, (p(0) * p(0) + p(1) * p(1)) / (a * a) + p(2) * p(2) / (b * b), 1e-15);  // on the surface
    const Vec3<double> normal = Vec3<double>(p(0) / (a * a), p(1) / (a * a), p(2) / (b * b)).normalized();
    const attsim::host::NedAxes ned = attsim::host::ned_axes(lat, lon);
    CHECK((ned.down + normal).norm() < 1e-15);
    CHECK((ned.north.cross(ned.east) - ned.down).norm() < 1e-15);  // right-handed
    const Vec3<double> up = attsim::host::geodetic_to_earth_fixed(lat, lon, 5000.0);
    CHECK(((up - p) + 5000.0 * ned.down).norm() < 1e-8);
  }
}
