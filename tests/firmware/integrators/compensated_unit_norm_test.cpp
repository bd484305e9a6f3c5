// compensated_unit_norm_test.cpp — a compensated quaternion is brought back to unit norm far below the
// scalar's resolution, without touching the quaternion itself.
//
// Every expectation is |q + e|² − 1 evaluated in long double from the scalar's q and e. The squared norm
// summed in the scalar itself is wrong by up to a few ulps (2e-7 in float), so a deviation or a
// correction formed that way, or with its exact product terms folded away, fails here.
#include <cmath>
#include <cstdint>
#include <limits>

#include "attsim/integrators/compensated_unit_norm.hpp"
#include "attsim/sim/simulator.hpp"
#include "support/random_attitude.hpp"

#include "CppUTest/TestHarness.h"

namespace {

// |q + e|² − 1 in long double.
template <typename T> long double exact_deviation(const T* q, const T* e) {
  long double s = 0;
  for (int i = 0; i < 4; ++i) {
    const long double v = static_cast<long double>(q[i]) + static_cast<long double>(e[i]);
    s += v * v;
  }
  return s - 1;
}

// Quaternions of uniformly random attitude with norms off by up to `off`, and error terms up to half an
// ulp of each component (the reproducible generator of the suites).
struct Cases {
  attsim::test::Random random{12345u};
  template <typename T> void next(T* q, T* e, double off) {
    const attsim::Vec4<double> v = random.unit_quaternion() * (1.0 + off * random.uniform(-1.0, 1.0));
    for (int i = 0; i < 4; ++i) {
      q[i] = static_cast<T>(v(i));
      const T ulp = std::nextafter(std::fabs(q[i]), T(2)) - std::fabs(q[i]);
      e[i] = static_cast<T>(random.uniform(-0.5, 0.5)) * ulp;
    }
  }
};

}  // namespace

TEST_GROUP(CompensatedUnitNorm){};

TEST(CompensatedUnitNorm, TheFloatDeviationIsExactToAFewUlpsOfItselfAndOfAnUlp) {
  // Bound: 8u|δ| (the last additions' rounding) + 8u² (the dropped Σ e², the small terms' rounding),
  // u = 2^-24. Premise: summed in float, the deviation is wrong by far more in some case.
  const long double u = static_cast<long double>(std::numeric_limits<float>::epsilon()) / 2;
  Cases cases;
  long double worst_excess = -1, worst_naive = 0;
  for (int k = 0; k < 20000; ++k) {
    float q[4], e[4];
    cases.next(q, e, 1e-6);
    const long double exact = exact_deviation(q, e);
    const float naive = (q[0] * q[0] + q[1] * q[1]) + (q[2] * q[2] + q[3] * q[3]) - 1.0f;
    const long double err = std::fabs(static_cast<long double>(attsim::unit_norm_deviation(q, e)) - exact);
    worst_excess = std::fmax(worst_excess, err - (8 * u * std::fabs(exact) + 8 * u * u));
    worst_naive = std::fmax(worst_naive, std::fabs(static_cast<long double>(naive) - exact));
  }
  CHECK(worst_naive > 1e-8L);
  CHECK(worst_excess <= 0);
}

TEST(CompensatedUnitNorm, TheDoubleDeviationIsExactToFarBelowAnUlp) {
  // The reference needs a wider long double (x86-64, aarch64); where long double is double (armhf) the
  // float case above is the check.
  if (std::numeric_limits<long double>::digits <= std::numeric_limits<double>::digits) return;
  Cases cases;
  long double worst = 0;
  for (int k = 0; k < 20000; ++k) {
    double q[4], e[4];
    cases.next(q, e, 1e-14);
    worst = std::fmax(worst, std::fabs(static_cast<long double>(attsim::unit_norm_deviation(q, e)) - exact_deviation(q, e)));
  }
  // long double carries 11 bits more than double: what is left is its own rounding, ~1e-19.
  CHECK(worst < 1e-18L);
}

TEST(CompensatedUnitNorm, TheCorrectionLeavesTheQuaternionAndBringsItsSumToUnitNormToSecondOrder) {
  const long double u = static_cast<long double>(std::numeric_limits<float>::epsilon()) / 2;
  Cases cases;
  for (int k = 0; k < 2000; ++k) {
    float q[4], e[4];
    cases.next(q, e, 1e-4);
    const float q_before[4] = {q[0], q[1], q[2], q[3]};
    const long double before = exact_deviation(q, e);
    attsim::compensated_unit_norm(q, e);
    for (int i = 0; i < 4; ++i) CHECK(q[i] == q_before[i]);
    // Second order, (3/4) δ², plus the rounding of the deviation and of the correction in e.
    CHECK(std::fabs(exact_deviation(q, e)) <= 0.75L * before * before + 8 * u * std::fabs(before) + 8 * u * u);
  }
}

TEST(CompensatedUnitNorm, TheSimulatorKeepsTheCompensatedQuaternionAtUnitNormEveryStep) {
  // The default satellite in float: RK4 and the float right-hand side move |q|² by ~1e-7 per 10^3
  // steps; after each step the compensated quaternion q + e is back at unit norm to ~ε², q + e being
  // the state the next step continues from.
  attsim::Simulator<float> sim;
  CHECK(sim.init(attsim::SimulatorParams<float>{}) == attsim::Status::ok);
  long double worst = 0;
  for (int i = 0; i < 5000; ++i) {
    CHECK(sim.step(1) == attsim::Status::ok);
    worst = std::fmax(worst, std::fabs(exact_deviation(sim.state().data(), sim.error_term().data())));
  }
  CHECK(worst < 1e-12L);
}
