// permanent_dipole_test.cpp — M = m × B_B with B_B_j = Σ_i a_ij B_O_i (docs/model.md §4), any field direction.
#include "attsim/torques/permanent_dipole.hpp"
#include "support/torque_fixture.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Mat3;
using attsim::Vec3;

namespace {
template <typename T> void check_against_component_formula(std::uint64_t seed) {
  attsim::test::Random rng(seed);
  for (int n = 0; n < attsim::test::kSamples; ++n) {
    attsim::PermanentDipole<T> magnet;
    magnet.enabled = true;
    magnet.m_B = rng.vector(1.0).cast<T>();
    const Vec3<double> B_O = rng.vector(4e-5);
    const auto c = attsim::test::make_context<T>(rng.unit_quaternion(), Vec3<double>(0.03, 0.03, 0.006),
                                                 attsim::test::kOmega0, B_O);
    const Mat3<double> a = attsim::test::direction_cosines(c);
    const Vec3<double> Bo = B_O.cast<T>().template cast<double>();
    double Bb[3];
    for (int j = 0; j < 3; ++j) Bb[j] = a(0, j) * Bo(0) + a(1, j) * Bo(1) + a(2, j) * Bo(2);
    const Vec3<double> m = magnet.m_B.template cast<double>();
    const Vec3<double> expected(m(1) * Bb[2] - m(2) * Bb[1], m(2) * Bb[0] - m(0) * Bb[2], m(0) * Bb[1] - m(1) * Bb[0]);
    const double scale = 1.0 * 4e-5 * 3.0;
    DOUBLES_EQUAL(0.0, (magnet.torque(c).template cast<double>() - expected).norm() / scale,
                  attsim::test::relative_tolerance<T>());
    const double expected_potential = -(m(0) * Bb[0] + m(1) * Bb[1] + m(2) * Bb[2]);
    DOUBLES_EQUAL(0.0, (static_cast<double>(magnet.potential(c)) - expected_potential) / scale,
                  attsim::test::relative_tolerance<T>());
  }
}
}  // namespace

TEST_GROUP(PermanentDipole){};

TEST(PermanentDipole, DoubleMatchesTheComponentFormula) { check_against_component_formula<double>(41); }

TEST(PermanentDipole, FloatMatchesTheComponentFormula) { check_against_component_formula<float>(42); }

TEST(PermanentDipole, TurnsTheMagnetTowardTheField) {
  // Field along orbital Y = body y at identity; magnet along body z: torque about −x turns z toward y.
  const auto c = attsim::test::make_context<double>(attsim::Vec4<double>(1, 0, 0, 0), Vec3<double>(0.03, 0.03, 0.006),
                                                    1e-3, Vec3<double>(0, 2.5e-5, 0));
  attsim::PermanentDipole<double> magnet;
  magnet.m_B = Vec3<double>(0, 0, 0.3);
  CHECK(magnet.torque(c)(0) < 0.0);
}
