// soak_test.cpp — the default satellite for 10^6 steps (28 hours, about 18 orbits) in float and double.
//
// Every step must succeed with a finite state and | |q| − 1 | within the bound of soak_run.hpp, and the
// clock must read t0 + N dt exactly (ticks × dt, never an accumulated sum). The Jacobi integral E is
// conserved by the equations (equatorial orbit, field constant in O); the discrete run lets it drift by
// rounding and by RK4's own error. Bound used: N ε, i.e. at most one unit ε of relative error in E
// per step, accumulated linearly. Measured (soak_test's output, and docs/reliability.md) it is about
// 0.1 ε per step in both precisions; RK4's part at dt = 0.1 s is below 1e-11 in double (it grows as
// dt^5: 1.5e-10 at dt = 0.2 s, 4.5e-9 at 0.4 s over the same 10^5 s). Tried: flipping the sign of any
// one torque (gravity gradient, magnet, shell, drag) gives a double drift of 4e-2 to 40, far beyond
// the bound; in float the drag flip (5e-2) stays under float's loose N ε = 0.12, the others do not.
#include <cstdint>
#include <cstdio>
#include <limits>

#include "default_satellite.hpp"
#include "soak/soak_run.hpp"

#include "CppUTest/TestHarness.h"

namespace {

constexpr std::uint64_t kSteps = 1000000;      //!< steps per scalar
constexpr std::uint64_t kEnergyEvery = 1000;   //!< steps between samples of E

template <typename T> void soak_million(const char* name) {
  const attsim::SimulatorParams<T> p = attsim::host::default_satellite<T>();
  const attsim::soak::SoakResult r = attsim::soak::run_soak<T>(p, kSteps, kEnergyEvery);
  std::printf("\n%s: %llu steps, max ||q|-1| = %.3Le (bound %.3Le), E drift end %.3Le, max %.3Le\n", name,
              static_cast<unsigned long long>(r.steps), r.q_norm_error_max, attsim::soak::q_norm_bound<T>(),
              r.energy_drift_end, r.energy_drift_max);
  CHECK_TEXT(r.status == attsim::Status::ok, attsim::status_name(r.status));
  CHECK(r.steps == kSteps);
  CHECK(r.finite);
  CHECK(r.q_norm_error_max <= attsim::soak::q_norm_bound<T>());
  const T t_expected = p.t0 + static_cast<T>(kSteps) * p.dt;
  CHECK(r.t_end == static_cast<long double>(t_expected));
  const long double bound = static_cast<long double>(kSteps) * static_cast<long double>(std::numeric_limits<T>::epsilon());
  CHECK(r.energy_drift_max <= bound);
}

}  // namespace

TEST_GROUP(Soak){};

TEST(Soak, DoubleMillionStepsStayNormalisedAndConserveE) { soak_million<double>("double"); }

TEST(Soak, FloatMillionStepsStayNormalisedAndConserveE) { soak_million<float>("float"); }
