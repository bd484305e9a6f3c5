// permanent_dipole_test.cpp — M = m × B_B (docs/model.md §4.4) from two independent constructions:
// the Lorentz forces on a current loop of the same moment, and the work of the dipole's energy −m·B
// under small rotations of the body, both evaluated in orbital axes.
#include <cmath>

#include "attsim/torques/permanent_dipole.hpp"
#include "support/torque_fixture.hpp"
#include "support/virtual_work.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Vec3;
using attsim::Vec4;

namespace {

// Torque [N m] of a uniform field B on a square loop of side 2a carrying the current I, the loop
// spanned by the unit vectors u, v and traversed from u toward v, so its moment is I (2a)² (u × v).
// Each side is straight in a uniform field: its force I dl × B acts at its midpoint.
Vec3<double> square_loop_torque(const Vec3<double>& u, const Vec3<double>& v, double a, double I, const Vec3<double>& B) {
  const Vec3<double> mid[4] = {a * u, a * v, -a * u, -a * v};
  const Vec3<double> dl[4] = {2 * a * v, -2 * a * u, -2 * a * v, 2 * a * u};
  Vec3<double> M = Vec3<double>::Zero();
  for (int s = 0; s < 4; ++s) M += mid[s].cross(I * dl[s].cross(B));
  return M;
}

template <typename T> void check_against_a_current_loop(std::uint64_t seed) {
  attsim::test::Random rng(seed);
  for (int n = 0; n < attsim::test::kSamples; ++n) {
    attsim::PermanentDipole<T> magnet;
    magnet.enabled = true;
    magnet.m_B = rng.vector(1.0).cast<T>();
    const Vec4<double> q = rng.unit_quaternion();
    const Vec3<double> B_O = rng.vector(4e-5);
    const auto c = attsim::test::make_context<T>(q, Vec3<double>(0.03, 0.03, 0.006), attsim::test::kOmega0, B_O);
    // The loop in orbital axes, normal along the magnet turned into O, area 0.01 m².
    const Vec3<double> m_O = attsim::test::rotate(q, magnet.m_B.template cast<double>());
    const Vec3<double> n_O = m_O.normalized();
    const Vec3<double> u = n_O.unitOrthogonal(), v = n_O.cross(u);
    const double a = 0.05, I = m_O.norm() / (4 * a * a);
    const Vec4<double> q_inverse(q(0), -q(1), -q(2), -q(3));
    const Vec3<double> expected_B = attsim::test::rotate(q_inverse, square_loop_torque(u, v, a, I, B_O.cast<T>().template cast<double>()));
    const double scale = m_O.norm() * B_O.norm();
    DOUBLES_EQUAL(0.0, (magnet.torque(c).template cast<double>() - expected_B).norm() / scale,
                  attsim::test::relative_tolerance<T>());
  }
}

template <typename T> void check_against_virtual_work(std::uint64_t seed) {
  attsim::test::Random rng(seed);
  for (int n = 0; n < attsim::test::kSamples; ++n) {
    attsim::PermanentDipole<T> magnet;
    magnet.enabled = true;
    magnet.m_B = rng.vector(1.0).cast<T>();
    const Vec4<double> q = rng.unit_quaternion();
    const Vec3<double> B_O = rng.vector(4e-5);
    const auto c = attsim::test::make_context<T>(q, Vec3<double>(0.03, 0.03, 0.006), attsim::test::kOmega0, B_O);
    const Vec3<double> m_B = magnet.m_B.template cast<double>(), B = B_O.cast<T>().template cast<double>();
    // Energy of a dipole in a field, in orbital axes: U = −m_O · B_O.
    const auto energy = [&](const Vec4<double>& qq) { return -attsim::test::rotate(qq, m_B).dot(B); };
    const Vec3<double> expected = attsim::test::torque_from_energy(q, energy, 1e-4);
    const double scale = m_B.norm() * B.norm();
    DOUBLES_EQUAL(0.0, (magnet.torque(c).template cast<double>() - expected).norm() / scale,
                  sizeof(T) == sizeof(double) ? 1e-8 : attsim::test::relative_tolerance<T>());
    // The model's potential is that energy.
    DOUBLES_EQUAL(0.0, (static_cast<double>(magnet.potential(c)) - energy(q)) / scale,
                  attsim::test::relative_tolerance<T>());
  }
}

}  // namespace

TEST_GROUP(PermanentDipole){};

TEST(PermanentDipole, DoubleIsTheTorqueOnACurrentLoopOfTheSameMoment) { check_against_a_current_loop<double>(41); }

TEST(PermanentDipole, FloatIsTheTorqueOnACurrentLoopOfTheSameMoment) { check_against_a_current_loop<float>(42); }

TEST(PermanentDipole, DoubleDoesTheWorkOfTheDipoleEnergyUnderSmallRotations) { check_against_virtual_work<double>(43); }

TEST(PermanentDipole, FloatDoesTheWorkOfTheDipoleEnergyUnderSmallRotations) { check_against_virtual_work<float>(44); }

TEST(PermanentDipole, TurnsTheMagnetTowardTheField) {
  // Field along orbital Y = body y at identity; magnet along body z: torque about −x turns z toward y.
  const auto c = attsim::test::make_context<double>(attsim::Vec4<double>(1, 0, 0, 0), Vec3<double>(0.03, 0.03, 0.006),
                                                    1e-3, Vec3<double>(0, 2.5e-5, 0));
  attsim::PermanentDipole<double> magnet;
  magnet.m_B = Vec3<double>(0, 0, 0.3);
  CHECK(magnet.torque(c)(0) < 0.0);
}
