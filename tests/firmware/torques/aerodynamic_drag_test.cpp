// aerodynamic_drag_test.cpp — M_aero against ω0²(h2a13 − h3a12, h3a11 − h1a13, h1a12 − h2a11), h = −Q r_cp/ω0².
#include "attsim/torques/aerodynamic_drag.hpp"
#include "support/torque_fixture.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Mat3;
using attsim::Vec3;

namespace {
template <typename T> void check_against_component_formula(std::uint64_t seed) {
  attsim::test::Random rng(seed);
  for (int n = 0; n < attsim::test::kSamples; ++n) {
    attsim::AerodynamicDrag<T> aero;
    aero.enabled = true;
    aero.force = static_cast<T>(rng.uniform(1e-7, 1e-5));
    aero.r_cp_B = rng.vector(0.05).cast<T>();
    const double w0 = attsim::test::kOmega0;
    const auto c = attsim::test::make_context<T>(rng.unit_quaternion(), Vec3<double>(0.03, 0.03, 0.006), w0,
                                                 Vec3<double>::Zero());
    const Mat3<double> a = attsim::test::direction_cosines(c);
    const double w02 = std::pow(static_cast<double>(c.omega0), 2);
    const Vec3<double> h = -static_cast<double>(aero.force) * aero.r_cp_B.template cast<double>() / w02;
    const Vec3<double> expected(w02 * (h(1) * a(0, 2) - h(2) * a(0, 1)), w02 * (h(2) * a(0, 0) - h(0) * a(0, 2)),
                                w02 * (h(0) * a(0, 1) - h(1) * a(0, 0)));
    const double scale = static_cast<double>(aero.force) * 0.05;
    DOUBLES_EQUAL(0.0, (aero.torque(c).template cast<double>() - expected).norm() / scale,
                  attsim::test::relative_tolerance<T>());
    // Its potential is −ω0² h·X̂_B = Q r_cp·X̂_B (paper 2, eq. 4).
    const double expected_potential = -w02 * (h(0) * a(0, 0) + h(1) * a(0, 1) + h(2) * a(0, 2));
    DOUBLES_EQUAL(0.0, (static_cast<double>(aero.potential(c)) - expected_potential) / scale,
                  attsim::test::relative_tolerance<T>());
  }
}
}  // namespace

TEST_GROUP(AerodynamicDrag){};

TEST(AerodynamicDrag, DoubleMatchesThePapersComponentFormula) { check_against_component_formula<double>(31); }

TEST(AerodynamicDrag, FloatMatchesThePapersComponentFormula) { check_against_component_formula<float>(32); }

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
