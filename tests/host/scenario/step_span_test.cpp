// step_span_test.cpp — the steps between two reports: all taken, in bounded calls, a stop and a failure
// each ending the span where they happen.
#include <cstdint>
#include <vector>

#include "scenario/step_span.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Status;
using attsim::host::kStepsPerCall;
using attsim::host::step_span;

namespace {

/// A stand-in for Simulator: records each step(n) call; the call numbered fail_at (from 1) fails.
struct CountingSim {
  std::vector<std::uint32_t> calls;
  std::uint64_t taken = 0;
  std::size_t fail_at = 0;
  Status step(std::uint32_t n) {
    calls.push_back(n);
    if (calls.size() == fail_at) return Status::non_finite_state;
    taken += n;
    return Status::ok;
  }
};

}  // namespace

TEST_GROUP(StepSpan){};

TEST(StepSpan, TakesEveryStepInCallsOfAtMostTheBound) {
  CountingSim sim;
  const std::uint64_t count = 3u * kStepsPerCall + 5u;
  const auto r = step_span(sim, count, [] { return false; });
  CHECK(r.status == Status::ok && !r.stopped);
  CHECK(r.steps == count && sim.taken == count);
  LONGS_EQUAL(4, static_cast<long>(sim.calls.size()));
  for (const std::uint32_t n : sim.calls) CHECK(n <= kStepsPerCall);
  LONGS_EQUAL(5, static_cast<long>(sim.calls.back()));
}

TEST(StepSpan, AStopIsAskedBeforeEachCallAndEndsTheSpanThere) {
  CountingSim sim;
  int asked = 0;
  const auto r = step_span(sim, 5u * kStepsPerCall, [&] { return ++asked == 3; });
  CHECK(r.stopped && r.status == Status::ok);
  LONGS_EQUAL(2, static_cast<long>(sim.calls.size()));  // the third ask came before the third call
  CHECK(r.steps == 2u * kStepsPerCall);
}

TEST(StepSpan, AFailingCallEndsTheSpanWithItsStatusAndTheStepsBeforeIt) {
  CountingSim sim;
  sim.fail_at = 2;
  const auto r = step_span(sim, 5u * kStepsPerCall, [] { return false; });
  CHECK(r.status == Status::non_finite_state && !r.stopped);
  LONGS_EQUAL(2, static_cast<long>(sim.calls.size()));
  CHECK(r.steps == kStepsPerCall);
}

TEST(StepSpan, NoStepsIsNoCall) {
  CountingSim sim;
  const auto r = step_span(sim, 0u, [] { return true; });
  CHECK(r.status == Status::ok && !r.stopped && r.steps == 0u && sim.calls.empty());
}
