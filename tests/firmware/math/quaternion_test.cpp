// quaternion_test.cpp — Hamilton product, rotation convention, DCM round trips and 1/|q|.
#include <cmath>
#include <limits>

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

namespace {
/// Largest |inverse_norm(n2) − 1/sqrt(n2)| / (1/sqrt(n2)) over n2 = 1 + k·step, k = −n … n, in units of
/// T's epsilon; the exact value in long double.
template <typename T> double worst_inverse_norm_error(T step, int n) {
  double worst = 0;
  for (int k = -n; k <= n; ++k) {
    const T n2 = T(1) + static_cast<T>(k) * step;
    const long double exact = 1.0L / std::sqrt(static_cast<long double>(n2));
    const long double err = std::fabs(static_cast<long double>(attsim::inverse_norm(n2)) - exact) / exact;
    const auto eps = static_cast<long double>(std::numeric_limits<T>::epsilon());
    worst = std::fmax(worst, static_cast<double>(err / eps));
  }
  return worst;
}
}  // namespace

TEST(Quaternion, InverseNormIsWithinAnUlpOnBothSidesOfTheSeriesLimit) {
  // The series covers |n2 − 1| ≤ 1024 ε; 2048 ε on either side reaches into the square-root branch.
  CHECK(worst_inverse_norm_error<double>(std::numeric_limits<double>::epsilon(), 2048) <= 1.0);
  CHECK(worst_inverse_norm_error<float>(std::numeric_limits<float>::epsilon(), 2048) <= 1.0);
  CHECK(worst_inverse_norm_error<double>(1e-3, 900) <= 1.0);  // far from 1: 1/sqrt
}

TEST(Quaternion, InverseNormOfZeroOrNanIsNotFinite) {
  CHECK(!std::isfinite(attsim::inverse_norm(0.0)));
  CHECK(std::isnan(attsim::inverse_norm(std::numeric_limits<double>::quiet_NaN())));
}
