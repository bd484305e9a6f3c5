// induced_magnetization_test.cpp — the soft shell ζ(−γ23γ33, γ13γ33, 0) of paper 1 and the general tensor K.
#include "attsim/torques/induced_magnetization.hpp"
#include "support/torque_fixture.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Mat3;
using attsim::Vec3;

namespace {
// Shell along body z on an equatorial orbit: the field is along N3 = Y, so γ_j3 = a_2j and
// ζ = k |B|² (paper 1 eq. 1.5, in SI).
template <typename T> void check_shell_against_paper1(std::uint64_t seed) {
  attsim::test::Random rng(seed);
  for (int n = 0; n < attsim::test::kSamples; ++n) {
    attsim::InducedMagnetization<T> shell;
    const double k = rng.uniform(10.0, 1000.0);
    CHECK(attsim::make_shell<T>(static_cast<T>(k), Vec3<T>(T(0), T(0), T(1)), shell) == attsim::Status::ok);
    const double B0 = 2.5e-5;
    const auto c = attsim::test::make_context<T>(rng.unit_quaternion(), Vec3<double>(0.03, 0.03, 0.006),
                                                 attsim::test::kOmega0, Vec3<double>(0, B0, 0));
    const Mat3<double> a = attsim::test::direction_cosines(c);
    const double Bf = static_cast<double>(static_cast<T>(B0));
    const double zeta = static_cast<double>(static_cast<T>(k)) * Bf * Bf;
    const double g13 = a(1, 0), g23 = a(1, 1), g33 = a(1, 2);
    const Vec3<double> expected(-zeta * g23 * g33, zeta * g13 * g33, 0.0);
    DOUBLES_EQUAL(0.0, (shell.torque(c).template cast<double>() - expected).norm() / zeta,
                  attsim::test::relative_tolerance<T>());
    // Potential −½ k (B·ê)² = −½ ζ γ33² (paper 1 eq. 1.6 term).
    DOUBLES_EQUAL(0.0, (static_cast<double>(shell.potential(c)) + 0.5 * zeta * g33 * g33) / zeta,
                  attsim::test::relative_tolerance<T>());
  }
}

template <typename T> void check_tensor_against_components(std::uint64_t seed) {
  attsim::test::Random rng(seed);
  for (int n = 0; n < attsim::test::kSamples; ++n) {
    Mat3<double> K;
    const Vec3<double> d = rng.vector(500.0), o = rng.vector(200.0);
    K << d(0), o(0), o(1), o(0), d(1), o(2), o(1), o(2), d(2);
    attsim::InducedMagnetization<T> ind;
    ind.enabled = true;
    ind.K = K.cast<T>();
    const Vec3<double> B_O = rng.vector(4e-5);
    const auto c = attsim::test::make_context<T>(rng.unit_quaternion(), Vec3<double>(0.03, 0.03, 0.006),
                                                 attsim::test::kOmega0, B_O);
    const Mat3<double> a = attsim::test::direction_cosines(c);
    const Mat3<double> Kd = ind.K.template cast<double>();
    const Vec3<double> Bo = B_O.cast<T>().template cast<double>();
    double Bb[3], m[3];
    for (int j = 0; j < 3; ++j) Bb[j] = a(0, j) * Bo(0) + a(1, j) * Bo(1) + a(2, j) * Bo(2);
    for (int i = 0; i < 3; ++i) m[i] = Kd(i, 0) * Bb[0] + Kd(i, 1) * Bb[1] + Kd(i, 2) * Bb[2];
    const Vec3<double> expected(m[1] * Bb[2] - m[2] * Bb[1], m[2] * Bb[0] - m[0] * Bb[2], m[0] * Bb[1] - m[1] * Bb[0]);
    const double scale = 1000.0 * 3.0 * 4e-5 * 4e-5;
    DOUBLES_EQUAL(0.0, (ind.torque(c).template cast<double>() - expected).norm() / scale,
                  attsim::test::relative_tolerance<T>());
  }
}
}  // namespace

TEST_GROUP(InducedMagnetization){};

TEST(InducedMagnetization, DoubleShellMatchesPaperOne) { check_shell_against_paper1<double>(51); }

TEST(InducedMagnetization, FloatShellMatchesPaperOne) { check_shell_against_paper1<float>(52); }

TEST(InducedMagnetization, DoubleTensorMatchesTheComponentFormula) { check_tensor_against_components<double>(53); }

TEST(InducedMagnetization, FloatTensorMatchesTheComponentFormula) { check_tensor_against_components<float>(54); }

TEST(InducedMagnetization, ShellAxisLengthDoesNotMatter) {
  attsim::InducedMagnetization<double> a, b;
  CHECK(attsim::make_shell<double>(100.0, Vec3<double>(0, 0, 1), a) == attsim::Status::ok);
  CHECK(attsim::make_shell<double>(100.0, Vec3<double>(0, 0, 7.5), b) == attsim::Status::ok);
  DOUBLES_EQUAL(0.0, (a.K - b.K).norm(), 1e-12);
}

TEST(InducedMagnetization, RejectsAZeroAxisAndAnAsymmetricTensorAndLeavesTheModelUntouched) {
  attsim::InducedMagnetization<double> s;
  CHECK(attsim::make_shell<double>(100.0, Vec3<double>::Zero(), s) == attsim::Status::zero_shell_axis);
  CHECK_FALSE(s.enabled);
  CHECK(attsim::make_shell<double>(static_cast<double>(NAN), Vec3<double>(1, 0, 0), s) == attsim::Status::non_finite_parameter);
  s.K(0, 1) = 1.0;
  CHECK(s.validate() == attsim::Status::asymmetric_susceptibility);
}
