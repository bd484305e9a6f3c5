// gravity_gradient_test.cpp — M_gg against 3ω0²((C−B)a32a33, (A−C)a33a31, (B−A)a31a32) (docs/model.md §4).
#include "attsim/torques/gravity_gradient.hpp"
#include "support/torque_fixture.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Mat3;
using attsim::Vec3;

namespace {
template <typename T> void check_against_component_formula(std::uint64_t seed) {
  attsim::test::Random rng(seed);
  attsim::GravityGradient<T> gg;
  for (int n = 0; n < attsim::test::kSamples; ++n) {
    const Vec3<double> J(rng.uniform(0.01, 0.05), rng.uniform(0.01, 0.05), rng.uniform(0.002, 0.01));
    const auto c = attsim::test::make_context<T>(rng.unit_quaternion(), J, attsim::test::kOmega0, Vec3<double>::Zero());
    const Mat3<double> a = attsim::test::direction_cosines(c);
    const Vec3<double> Jc = c.inertia.template cast<double>();
    const double A = Jc(0), B = Jc(1), C = Jc(2), k = 3.0 * std::pow(static_cast<double>(c.omega0), 2);
    const Vec3<double> expected(k * (C - B) * a(2, 1) * a(2, 2), k * (A - C) * a(2, 2) * a(2, 0),
                                k * (B - A) * a(2, 0) * a(2, 1));
    const double scale = k * J.maxCoeff();
    DOUBLES_EQUAL(0.0, (gg.torque(c).template cast<double>() - expected).norm() / scale,
                  attsim::test::relative_tolerance<T>());
    const double expected_potential =
        1.5 * std::pow(static_cast<double>(c.omega0), 2) * (A * a(2, 0) * a(2, 0) + B * a(2, 1) * a(2, 1) + C * a(2, 2) * a(2, 2));
    DOUBLES_EQUAL(0.0, (static_cast<double>(gg.potential(c)) - expected_potential) / scale,
                  attsim::test::relative_tolerance<T>());
  }
}
}  // namespace

TEST_GROUP(GravityGradient){};

TEST(GravityGradient, DoubleMatchesThePapersComponentFormula) { check_against_component_formula<double>(21); }

TEST(GravityGradient, FloatMatchesThePapersComponentFormula) { check_against_component_formula<float>(22); }

TEST(GravityGradient, VanishesWhenAPrincipalAxisIsRadial) {
  const auto c = attsim::test::make_context<double>(attsim::Vec4<double>(1, 0, 0, 0), Vec3<double>(0.03, 0.02, 0.01),
                                                    1e-3, Vec3<double>::Zero());
  DOUBLES_EQUAL(0.0, attsim::GravityGradient<double>{}.torque(c).norm(), 0.0);
}

TEST(GravityGradient, RestoresAPitchedBodyWhoseLongAxisIsNearRadial) {
  // Long (minimum-inertia) axis z near the radius vector, pitched by +0.1 rad: the restoring torque
  // about y opposes the pitch; a body with B > A is pushed back toward Z, never away from it.
  const double th = 0.1;
  const attsim::Vec4<double> q(std::cos(th / 2), 0, std::sin(th / 2), 0);
  const auto c = attsim::test::make_context<double>(q, Vec3<double>(0.03, 0.03, 0.006), 1e-3, Vec3<double>::Zero());
  CHECK(attsim::GravityGradient<double>{}.torque(c)(1) < 0.0);
}
