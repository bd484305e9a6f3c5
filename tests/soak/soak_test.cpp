// soak_test.cpp — the default satellite for 10^6 steps (28 hours, about 18 orbits) in float and double.
//
// Every step must succeed with a finite state and | |q| − 1 | within the bound of soak_run.hpp, and the
// clock must read t0 + N dt exactly (ticks × dt, never an accumulated sum). The Jacobi integral E is
// conserved by the equations (equatorial orbit, field constant in O); the discrete run lets it drift by
// rounding and by RK4's own error. Every sample k must stay within the envelope of soak_run.hpp,
//   |E_k − E0| / |E0| ≤ ε (10^4 + k/4),
// a bound taken from measurement (this test's output and a per-sample print, RelWithDebInfo, x86-64),
// not a proof. Its parts:
// - a floor: over the first 3·10^4 steps (3000 s) the drift reaches at most 1.2e-4 in float (980 ε)
//   and 9.0e-13 in double (4050 ε). The floor 10^4 ε leaves a factor 2.5 over the larger;
// - a secular part: after that the drift grows linearly, 0.04 ε per step in both precisions (10^6 steps:
//   4.9e-3 float, 9.1e-12 double). The slope ε/4 per step leaves a factor 6.
// Over all samples the largest drift / envelope is 0.22 (float) and 0.31 (double).
// A sign-flipped torque moves E by an amount that does not shrink with ε. Tried: with the drag torque's
// sign flipped, the float drift leaves the envelope after 6·10^3 steps and reaches 13 times it (4.2e-2),
// the double one 7·10^9 times. The former bound, N ε at the end only (0.12 in float), let the flipped
// drag pass in float.
#include <cstdint>
#include <cstdio>

#include "default_satellite.hpp"
#include "soak/soak_run.hpp"

#include "CppUTest/TestHarness.h"

namespace {

constexpr std::uint64_t kSteps = 1000000;      //!< steps per scalar
constexpr std::uint64_t kEnergyEvery = 1000;   //!< steps between samples of E

template <typename T> void soak_million(const char* name) {
  const attsim::SimulatorParams<T> p = attsim::host::default_satellite<T>();
  const attsim::soak::SoakResult r = attsim::soak::run_soak<T>(p, kSteps, kEnergyEvery);
  std::printf("\n%s: %llu steps, max ||q|-1| = %.3Le (bound %.3Le), E drift end %.3Le, max %.3Le, "
              "max drift / envelope %.3Le\n", name, static_cast<unsigned long long>(r.steps), r.q_norm_error_max,
              attsim::soak::q_norm_bound<T>(), r.energy_drift_end, r.energy_drift_max, r.energy_envelope_max);
  CHECK_TEXT(r.status == attsim::Status::ok, attsim::status_name(r.status));
  CHECK(r.steps == kSteps);
  CHECK(r.finite);
  CHECK(r.q_norm_error_max <= attsim::soak::q_norm_bound<T>());
  const T t_expected = p.t0 + static_cast<T>(kSteps) * p.dt;
  CHECK(r.t_end == static_cast<long double>(t_expected));
  CHECK(r.energy_envelope_max <= 1.0L);
}

}  // namespace

TEST_GROUP(Soak){};

TEST(Soak, DoubleMillionStepsStayNormalisedAndConserveE) { soak_million<double>("double"); }

TEST(Soak, FloatMillionStepsStayNormalisedAndConserveE) { soak_million<float>("float"); }
