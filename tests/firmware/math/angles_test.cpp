// angles_test.cpp — docs/model.md §1's pitch/yaw/roll table and the angle ↔ DCM ↔ quaternion round trips.
#include <cmath>

#include "attsim/math/angles.hpp"
#include "attsim/math/quaternion.hpp"
#include "support/random_attitude.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Mat3;
using attsim::Vec3;
using attsim::Vec4;

namespace {
// Active elementary rotations, written out independently of the firmware's table.
Mat3<double> rot_x(double g) {
  Mat3<double> r;
  r << 1, 0, 0, 0, std::cos(g), -std::sin(g), 0, std::sin(g), std::cos(g);
  return r;
}
Mat3<double> rot_y(double a) {
  Mat3<double> r;
  r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return r;
}
Mat3<double> rot_z(double b) {
  Mat3<double> r;
  r << std::cos(b), -std::sin(b), 0, std::sin(b), std::cos(b), 0, 0, 0, 1;
  return r;
}
}  // namespace

TEST_GROUP(Angles){};

TEST(Angles, DcmIsTheProductOfRotationsAboutYThenZThenX) {
  attsim::test::Random rng(10);
  for (int n = 0; n < 300; ++n) {
    const Vec3<double> ang(rng.uniform(-M_PI, M_PI), rng.uniform(-M_PI / 2, M_PI / 2), rng.uniform(-M_PI, M_PI));
    const Mat3<double> expected = rot_y(ang(0)) * rot_z(ang(1)) * rot_x(ang(2));
    DOUBLES_EQUAL(0.0, (attsim::dcm_from_angles<double>(ang) - expected).norm(), 1e-15);
  }
}

TEST(Angles, TableEntriesMatchModelSectionOne) {
  const double a = 0.3, b = -0.4, g = 1.1;
  const Mat3<double> m = attsim::dcm_from_angles<double>(Vec3<double>(a, b, g));
  DOUBLES_EQUAL(std::cos(a) * std::cos(b), m(0, 0), 1e-15);
  DOUBLES_EQUAL(std::sin(a) * std::sin(g) - std::cos(a) * std::sin(b) * std::cos(g), m(0, 1), 1e-15);
  DOUBLES_EQUAL(std::sin(b), m(1, 0), 1e-15);
  DOUBLES_EQUAL(-std::cos(b) * std::sin(g), m(1, 2), 1e-15);
  DOUBLES_EQUAL(-std::sin(a) * std::cos(b), m(2, 0), 1e-15);
  DOUBLES_EQUAL(std::cos(a) * std::cos(g) - std::sin(a) * std::sin(b) * std::sin(g), m(2, 2), 1e-15);
}

TEST(Angles, PitchTiltsTheBodyXAxisTowardMinusZ) {
  // α = +90°: body x lies along orbital −Z (a31 = −sinα cosβ = −1).
  const Mat3<double> m = attsim::dcm_from_angles<double>(Vec3<double>(M_PI / 2, 0, 0));
  DOUBLES_EQUAL(-1.0, m(2, 0), 1e-15);
}

TEST(Angles, AnglesRoundTripThroughDcmAndQuaternion) {
  attsim::test::Random rng(11);
  for (int n = 0; n < 300; ++n) {
    const Vec3<double> ang(rng.uniform(-3.1, 3.1), rng.uniform(-1.5, 1.5), rng.uniform(-3.1, 3.1));
    const Mat3<double> c = attsim::dcm_from_angles<double>(ang);
    DOUBLES_EQUAL(0.0, (attsim::angles_from_dcm<double>(c) - ang).norm(), 1e-13);
    const Vec4<double> q = attsim::quaternion_from_dcm<double>(c);
    const Mat3<double> c2 = attsim::dcm_from_quaternion<double>(q);
    DOUBLES_EQUAL(0.0, (attsim::angles_from_dcm<double>(c2) - ang).norm(), 1e-13);
  }
}

TEST(Angles, GimbalLockReturnsZeroRollAndAnEquivalentAttitude) {
  for (double sb : {1.0, -1.0}) {
    const Vec3<double> ang(0.7, sb * M_PI / 2, -0.4);
    const Mat3<double> c = attsim::dcm_from_angles<double>(ang);
    const Vec3<double> back = attsim::angles_from_dcm<double>(c);
    DOUBLES_EQUAL(0.0, back(2), 0.0);
    DOUBLES_EQUAL(sb * M_PI / 2, back(1), 1e-7);
    DOUBLES_EQUAL(0.0, (attsim::dcm_from_angles<double>(back) - c).norm(), 1e-12);
  }
}

TEST(Angles, FloatRoundTripIsAccurateToSinglePrecision) {
  attsim::test::Random rng(12);
  for (int n = 0; n < 300; ++n) {
    const Vec3<float> ang(static_cast<float>(rng.uniform(-3.1, 3.1)), static_cast<float>(rng.uniform(-1.5, 1.5)),
                          static_cast<float>(rng.uniform(-3.1, 3.1)));
    const Vec3<float> back = attsim::angles_from_dcm<float>(attsim::dcm_from_angles<float>(ang));
    DOUBLES_EQUAL(0.0, static_cast<double>((back - ang).norm()), 2e-5);
  }
}
