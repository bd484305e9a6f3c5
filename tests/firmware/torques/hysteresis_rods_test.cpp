// hysteresis_rods_test.cpp — the rod model against its limbs' closed forms and the published loop areas
// (Gerhardt & Palo, Acta Astronautica 127 (2016), Table 2), and its parameter checks.
#include <cmath>
#include <limits>
#include <string>

#include "attsim/torques/hysteresis_rods.hpp"
#include "support/hysteresis_loop.hpp"

#include "CppUTest/TestHarness.h"

using attsim::HysteresisRod;
using attsim::HysteresisRodCoefficients;
using attsim::HysteresisRods;
using attsim::Status;
using attsim::Vec3;
using attsim::test::rod_of;

TEST_GROUP(HysteresisRodLimbs){};

// B(±H_c) = 0 on its limb, B(0) = ±B_r, |B| → B_s, for both materials of Table 2.
TEST(HysteresisRodLimbs, CrossZeroAtTheCoercivityAndHoldTheRemanenceAtZeroField) {
  for (const HysteresisRod<double>& r : {rod_of(1.59, 0.35, 0.73), rod_of(0.3381, 6.0618e-4, 0.3)}) {
    DOUBLES_EQUAL(0.0, r.limb(r.coercivity, true), 1e-16);
    DOUBLES_EQUAL(0.0, r.limb(-r.coercivity, false), 1e-16);
    DOUBLES_EQUAL(-r.remanence, r.limb(0.0, true), 1e-12 * r.remanence);
    DOUBLES_EQUAL(r.remanence, r.limb(0.0, false), 1e-12 * r.remanence);
    // (2 B_s/π) atan(x) = B_s − (2 B_s/π)/x + O(x⁻³): within 1e-6 B_s at p H = 1e6.
    const double H_far = 1e6 / r.shape();
    DOUBLES_EQUAL(r.saturation, r.limb(H_far, true), 1e-6 * r.saturation);
    DOUBLES_EQUAL(-r.saturation, r.limb(-H_far, false), 1e-6 * r.saturation);
  }
}

// On the active limb the state equation is the limb's slope times Ḣ, (2 p B_s/π) cos²(π B/(2 B_s)) Ḣ,
// here compared with a central difference of the limb itself; on the opposite limb (just after a
// reversal) it is zero.
TEST(HysteresisRodLimbs, TheStateEquationFollowsTheActiveLimbAndIsFlatOnTheOppositeOne) {
  const HysteresisRod<double> r = rod_of(1.59, 0.35, 0.73);
  const HysteresisRodCoefficients<double> k = HysteresisRodCoefficients<double>::from(r);
  for (double H : {-30.0, -5.0, -1.0, 0.0, 0.7, 1.59, 3.0, 12.0, 40.0}) {
    const double h = 1e-4;  // difference error ~1e-10 relative, rounding ~1e-9 at the flattest point
    const double up = (r.limb(H + h, true) - r.limb(H - h, true)) / (2 * h);
    const double down = (r.limb(H + h, false) - r.limb(H - h, false)) / (2 * h);
    DOUBLES_EQUAL(up * 2.5, k.flux_rate(r.limb(H, true), H, 2.5), 1e-7 * up * 2.5);
    DOUBLES_EQUAL(down * -0.5, k.flux_rate(r.limb(H, false), H, -0.5), 1e-7 * down * 0.5);
    DOUBLES_EQUAL(0.0, k.flux_rate(r.limb(H, false), H, 2.5), 1e-9 * up);
    DOUBLES_EQUAL(0.0, k.flux_rate(r.limb(H, true), H, -0.5), 1e-9 * down);
  }
}

TEST(HysteresisRodLimbs, TheFloatStateEquationAgreesWithTheDoubleOne) {
  HysteresisRod<float> rf;
  rf.volume = 1e-6f;
  rf.coercivity = 1.59f;
  rf.remanence = 0.35f;
  rf.saturation = 0.73f;
  const HysteresisRod<double> rd = rod_of(1.59, 0.35, 0.73);
  const auto kf = HysteresisRodCoefficients<float>::from(rf);
  const auto kd = HysteresisRodCoefficients<double>::from(rd);
  for (double B : {-0.7299, -0.5, -0.1, 0.0, 0.2, 0.6, 0.7299})
    for (double H : {-20.0, -1.0, 0.5, 8.0}) {
      const double ref = kd.flux_rate(B, H, 3.0);
      DOUBLES_EQUAL(ref, static_cast<double>(kf.flux_rate(static_cast<float>(B), static_cast<float>(H), 3.0f)),
                    2e-5 * std::fabs(ref) + 1e-9);
    }
}

namespace {

constexpr long double kPiL = 3.141592653589793238462643383279502884L;

// p = tan(π B_r/(2 B_s))/H_c [m/A] and u = π B/(2 B_s), in long double with the library's tan.
template <typename T> long double paper_shape(const HysteresisRod<T>& r) {
  const long double Br = static_cast<long double>(r.remanence), Bs = static_cast<long double>(r.saturation),
                    Hc = static_cast<long double>(r.coercivity);
  return std::tan(kPiL * Br / (2 * Bs)) / Hc;
}
template <typename T> long double paper_angle(const HysteresisRod<T>& r, T B) {
  return kPiL * static_cast<long double>(B) / (2 * static_cast<long double>(r.saturation));
}

// The state equation as the paper writes it (Gerhardt & Palo 2010, eqs. 20–21), in long double with the
// library's tan and cos: dB/dt = (2 p B_s/π) cos²u ((H − H_opp)/(2 H_c))² Ḣ, H_opp = tan(u)/p − sgn(Ḣ) H_c.
template <typename T> long double paper_flux_rate(const HysteresisRod<T>& r, T B, T H, T H_dot) {
  const long double Bs = static_cast<long double>(r.saturation), Hc = static_cast<long double>(r.coercivity);
  const long double p = paper_shape(r), u = paper_angle(r, B);
  const long double H_opp = std::tan(u) / p - (H_dot > T(0) ? Hc : -Hc);
  const long double bracket = (static_cast<long double>(H) - H_opp) / (2 * Hc);
  const long double c = std::cos(u);
  return 2 * p * Bs / kPiL * c * c * bracket * bracket * static_cast<long double>(H_dot);
}

// flux_rate against paper_flux_rate at B = b B_s and H = H_mid + f H_c, H_mid = tan(u)/p the field midway
// between the limbs at this B: (H − H_opp)/(2 H_c) is (1 + f)/2 for Ḣ > 0 and (f − 1)/2 for Ḣ < 0, so
// f = −1/2, 0, 1/2 put B strictly between the limbs with squared brackets 1/16, 1/4, 9/16 (f = 0:
// H − H_opp = ±H_c). Within ulps·ε relative.
template <typename T> void check_interior_flux_rates(const HysteresisRod<T>& r, double ulps) {
  const HysteresisRodCoefficients<T> k = HysteresisRodCoefficients<T>::from(r);
  const double eps = static_cast<double>(std::numeric_limits<T>::epsilon());
  for (double b : {-0.4, -0.25, 0.0, 0.1, 0.4})
    for (double f : {-0.5, 0.0, 0.5})
      for (T H_dot : {T(2.5), T(-0.5)}) {
        const T B = static_cast<T>(b * static_cast<double>(r.saturation));
        const long double H_mid = std::tan(paper_angle(r, B)) / paper_shape(r);
        const T H = static_cast<T>(H_mid + static_cast<long double>(f) * static_cast<long double>(r.coercivity));
        const double expected = static_cast<double>(paper_flux_rate(r, B, H, H_dot));
        DOUBLES_EQUAL(expected, static_cast<double>(k.flux_rate(B, H, H_dot)), ulps * eps * std::fabs(expected));
      }
}

}  // namespace

// Inside the loop the bracket ((H − H_opp)/(2 H_c))² is strictly between 0 and 1, the only place where its
// exponent shows (on the limbs it is 0 or 1, so a bracket to the first power passes every limb check).
// The expected rates are the paper's form in long double, not the firmware's rewriting
// (H_rev cos u − sin u/p)² with its polynomial sine and cosine. The rewriting cancels H_rev cos u against
// sin u/p, which at these points amplifies the rounding of the difference up to four times: hence 8 ε in
// double (16 ε in float).
TEST(HysteresisRodLimbs, BetweenTheLimbsTheStateEquationIsThePapersWithTheBracketSquared) {
  check_interior_flux_rates(rod_of(1.59, 0.35, 0.73), 8.0);
  HysteresisRod<float> rf;
  rf.volume = 1e-6f;
  rf.coercivity = 1.59f;
  rf.remanence = 0.35f;
  rf.saturation = 0.73f;
  check_interior_flux_rates(rf, 16.0);
}

TEST_GROUP(HysteresisRodLoop){};

// Table 2 of Gerhardt & Palo 2016: H = 20 sin(2π t) A/m, steady loop areas 4.312 and 0.0448 J/m³; the
// minor loop lies inside the limbs, so its area is below the area between them.
TEST(HysteresisRodLoop, TheSteadyLoopAreaMatchesThePublishedTableWithinFivePercent) {
  const HysteresisRod<double> hymu = rod_of(1.59, 0.35, 0.73);
  const HysteresisRod<double> soft = rod_of(0.3381, 6.0618e-4, 0.3);
  const double a1 = attsim::test::steady_loop_area(hymu, 20.0);
  const double a2 = attsim::test::steady_loop_area(soft, 20.0);
  UT_PRINT(("loop areas at 20 A/m: " + std::to_string(a1) + " J/m^3 (limbs " + std::to_string(attsim::test::limb_area(hymu, 20.0)) +
            "), " + std::to_string(a2) + " J/m^3 (limbs " + std::to_string(attsim::test::limb_area(soft, 20.0)) + ")").c_str());
  DOUBLES_EQUAL(4.312, a1, 0.05 * 4.312);
  DOUBLES_EQUAL(0.0448, a2, 0.05 * 0.0448);
  CHECK(a1 < attsim::test::limb_area(hymu, 20.0));
  CHECK(a2 < attsim::test::limb_area(soft, 20.0));
  CHECK(a1 > 0.0);
  CHECK(a2 > 0.0);
}

// The loop closes: after the first cycle, B returns to the same value each period, so the area of the
// last cycle does not depend on how many cycles ran before it.
TEST(HysteresisRodLoop, TheLoopIsSteadyAfterTheFirstCycle) {
  const HysteresisRod<double> hymu = rod_of(1.59, 0.35, 0.73);
  DOUBLES_EQUAL(attsim::test::steady_loop_area(hymu, 20.0, 20000, 2),
                attsim::test::steady_loop_area(hymu, 20.0, 20000, 4), 1e-9);
}

TEST_GROUP(HysteresisRodValidation){};

TEST(HysteresisRodValidation, EachInvalidParameterHasItsOwnStatus) {
  const HysteresisRod<double> good = rod_of(1.59, 0.35, 0.73);
  CHECK(good.validate() == Status::ok);
  HysteresisRod<double> r = good;
  r.axis_B.setZero();
  CHECK(r.validate() == Status::zero_rod_axis);
  r = good;
  r.volume = 0.0;
  CHECK(r.validate() == Status::non_positive_rod_volume);
  r = good;
  r.coercivity = -1.0;
  CHECK(r.validate() == Status::non_positive_rod_coercivity);
  r = good;
  r.saturation = 0.0;
  CHECK(r.validate() == Status::non_positive_rod_saturation);
  r = good;
  r.remanence = 0.73;  // B_r = B_s
  CHECK(r.validate() == Status::invalid_rod_remanence);
  r.remanence = 0.0;
  CHECK(r.validate() == Status::invalid_rod_remanence);
  r = good;
  r.has_initial_flux_density = true;
  r.initial_flux_density = -0.73;
  CHECK(r.validate() == Status::rod_flux_density_out_of_range);
  r.initial_flux_density = 0.72;
  CHECK(r.validate() == Status::ok);
  r = good;
  r.remanence = std::numeric_limits<double>::quiet_NaN();
  CHECK(r.validate() == Status::non_finite_parameter);
}

TEST(HysteresisRodValidation, TheSetChecksItsCountAndEveryRodInUse) {
  HysteresisRods<double, 2> set;
  set.count = 3;
  CHECK(set.validate() == Status::too_many_rods);
  set.count = -1;
  CHECK(set.validate() == Status::too_many_rods);
  set.count = 1;
  CHECK(set.validate() == Status::non_positive_rod_volume);  // a default rod is not a rod yet
  set.rods[0] = rod_of(1.59, 0.35, 0.73);
  CHECK(set.validate() == Status::ok);  // rods[1] is not in use
}

// Identical rods are evaluated as one of their total volume: a total whose moment would overflow the
// scalar is refused, though each rod alone is valid.
TEST(HysteresisRodValidation, RodsWhoseTotalVolumeOverflowsTheScalarAreRefused) {
  HysteresisRods<float, 2> set;
  set.count = 2;
  for (HysteresisRod<float>& r : set.rods) {
    r.axis_B = Vec3<float>(1.0f, 0.0f, 0.0f);
    r.coercivity = 1.59f;
    r.remanence = 0.35f;
    r.saturation = 0.73f;
    r.volume = 0.6f * std::numeric_limits<float>::max() * attsim::Constants<float>::vacuum_permeability;
    CHECK(r.validate() == Status::ok);
  }
  CHECK(set.validate() == Status::non_finite_parameter);
  set.count = 1;
  CHECK(set.validate() == Status::ok);
}

TEST(HysteresisRodValidation, ConstrainHoldsTheFluxDensityStrictlyInsideSaturationAndSaysWhich) {
  HysteresisRods<double, 3> set;
  set.count = 3;
  for (int i = 0; i < 3; ++i) set.rods[i] = rod_of(1.59, 0.35, 0.73);
  set.prepare();
  double B[3] = {0.5, 0.731, -0.9};
  LONGS_EQUAL(0x6u, set.constrain(B));
  DOUBLES_EQUAL(0.5, B[0], 0.0);
  CHECK(B[1] < 0.73 && B[1] > 0.73 * (1 - 1e-14));
  CHECK(B[2] > -0.73 && B[2] < -0.73 * (1 - 1e-14));
  LONGS_EQUAL(0u, set.constrain(B));  // once held, it is inside
}
