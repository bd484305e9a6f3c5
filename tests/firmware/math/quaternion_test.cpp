// quaternion_test.cpp — Hamilton product, rotation convention and DCM round trips.
#include "attsim/math/quaternion.hpp"
#include "support/random_attitude.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Mat3;
using attsim::Vec3;
using attsim::Vec4;

TEST_GROUP(Quaternion){};

TEST(Quaternion, HamiltonProductHasIjEqualK) {
  const Vec4<double> i(0, 1, 0, 0), j(0, 0, 1, 0), k(0, 0, 0, 1);
  CHECK((attsim::quaternion_multiply<double>(i, j) - k).norm() == 0.0);
  CHECK((attsim::quaternion_multiply<double>(j, i) + k).norm() == 0.0);
}

TEST(Quaternion, DcmRotatesLikeTheSandwichProduct) {
  attsim::test::Random rng(1);
  for (int n = 0; n < 300; ++n) {
    const Vec4<double> q = rng.unit_quaternion();
    const Vec3<double> v = rng.vector(1.0);
    const Vec4<double> vq(0, v(0), v(1), v(2));
    const Vec4<double> r = attsim::quaternion_multiply<double>(
        attsim::quaternion_multiply<double>(q, vq), attsim::quaternion_conjugate<double>(q));
    const Vec3<double> expected(r(1), r(2), r(3));
    const Vec3<double> got = attsim::dcm_from_quaternion<double>(q) * v;
    DOUBLES_EQUAL(0.0, (got - expected).norm(), 1e-15);
  }
}

TEST(Quaternion, DcmIsProperOrthogonalEvenForNonUnitQuaternions) {
  attsim::test::Random rng(2);
  for (int n = 0; n < 300; ++n) {
    const Vec4<double> q = rng.uniform(0.5, 2.0) * rng.unit_quaternion();
    const Mat3<double> c = attsim::dcm_from_quaternion<double>(q);
    DOUBLES_EQUAL(0.0, (c * c.transpose() - Mat3<double>::Identity()).norm(), 1e-14);
    DOUBLES_EQUAL(1.0, c.determinant(), 1e-14);
  }
}

TEST(Quaternion, DcmToQuaternionRoundTripsUpToSign) {
  attsim::test::Random rng(3);
  for (int n = 0; n < 300; ++n) {
    Vec4<double> q = rng.unit_quaternion();
    if (q(0) < 0) q = -q;
    const Vec4<double> back = attsim::quaternion_from_dcm<double>(attsim::dcm_from_quaternion<double>(q));
    DOUBLES_EQUAL(0.0, (back - q).norm(), 1e-14);
  }
}

TEST(Quaternion, DcmToQuaternionHandlesHalfTurnsAboutEachAxis) {
  for (int axis = 0; axis < 3; ++axis) {
    Vec4<double> q = Vec4<double>::Zero();
    q(1 + axis) = 1.0;  // 180 degrees about body axis `axis`
    const Vec4<double> back = attsim::quaternion_from_dcm<double>(attsim::dcm_from_quaternion<double>(q));
    DOUBLES_EQUAL(1.0, std::fabs(back.dot(q)), 1e-15);
  }
}

TEST(Quaternion, FloatDcmMatchesDouble) {
  attsim::test::Random rng(4);
  for (int n = 0; n < 300; ++n) {
    const Vec4<double> q = rng.unit_quaternion();
    const Vec4<float> qf = q.cast<float>();
    const Mat3<double> expected = attsim::dcm_from_quaternion<double>(qf.cast<double>());
    const Mat3<float> got = attsim::dcm_from_quaternion<float>(qf);
    DOUBLES_EQUAL(0.0, (got.cast<double>() - expected).norm(), 1e-6);
  }
}
