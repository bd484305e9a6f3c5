// assert_test.cpp — a failed ATTSIM_ASSERT, and a failed check of Eigen's, reach the hook a flight build
// defines (core/assert.hpp), with the file, line and condition.
//
// The hook must be defined before any attsim or Eigen header, and Eigen checks only without NDEBUG, which
// the host's optimised build defines: this unit undefines it.
#undef NDEBUG

namespace {
int hook_calls = 0;                //!< failures the hook received
const char* hook_expression = "";  //!< the condition of the last one
int hook_line = 0;                 //!< its line

/// The test's fault handler: records the failure and returns.
void record_failure(const char* file, int line, const char* expression) {
  static_cast<void>(file);
  ++hook_calls;
  hook_line = line;
  hook_expression = expression;
}
}  // namespace

#define ATTSIM_ASSERT_HOOK(file, line, expr) record_failure(file, line, expr)

#include <cstring>

#include "attsim/core/assert.hpp"
#include "attsim/core/types.hpp"

#include "CppUTest/TestHarness.h"

TEST_GROUP(AssertHook) {
  void setup() override {
    hook_calls = 0;
    hook_expression = "";
    hook_line = 0;
  }
};

TEST(AssertHook, AFailedAssertionCallsTheHookWithItsConditionAndLine) {
  const int one = 1;
  ATTSIM_ASSERT(one == 1);
  LONGS_EQUAL(0, hook_calls);
  const int line = __LINE__ + 1;
  ATTSIM_ASSERT(one == 2);
  LONGS_EQUAL(1, hook_calls);
  LONGS_EQUAL(line, hook_line);
  STRCMP_EQUAL("one == 2", hook_expression);
}

TEST(AssertHook, EigensOwnChecksGoToTheSameHook) {
  attsim::Vec3<double> v(1.0, 2.0, 3.0);
  // A block past the end: Eigen checks its bounds (the block is never read).
  const int start = static_cast<int>(v(0)) + 1;
  static_cast<void>(v.segment(start, 3));
  CHECK(hook_calls >= 1);
  CHECK(std::strstr(hook_expression, "size") != nullptr || std::strstr(hook_expression, "start") != nullptr);
}
