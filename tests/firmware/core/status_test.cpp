// status_test.cpp — every status has a distinct name.
#include <cstring>

#include "attsim/core/status.hpp"
#include "attsim/attsim.h"

#include "CppUTest/TestHarness.h"

TEST_GROUP(Status){};

TEST(Status, EveryCodeHasADistinctNonEmptyName) {
  for (int i = 0; i < attsim::status_count; ++i) {
    const char* a = attsim::status_name(static_cast<attsim::Status>(i));
    CHECK(std::strlen(a) > 0);
    CHECK(std::strcmp("unknown", a) != 0);
    for (int j = 0; j < i; ++j) CHECK(std::strcmp(attsim::status_name(static_cast<attsim::Status>(j)), a) != 0);
  }
}

TEST(Status, OutOfRangeValuesAreNamedUnknown) {
  STRCMP_EQUAL("unknown", attsim::status_name(static_cast<attsim::Status>(attsim::status_count)));
  STRCMP_EQUAL("unknown", attsim::status_name(static_cast<attsim::Status>(-1)));
}

TEST(Status, CEnumMatchesTheCppEnum) {
  LONGS_EQUAL(static_cast<int>(attsim::Status::energy_undefined), ATTSIM_ENERGY_UNDEFINED);
  LONGS_EQUAL(static_cast<int>(attsim::Status::epoch_out_of_range), ATTSIM_EPOCH_OUT_OF_RANGE);
  LONGS_EQUAL(static_cast<int>(attsim::Status::non_finite_state), ATTSIM_NON_FINITE_STATE);
  STRCMP_EQUAL("zero_shell_axis", attsim_status_name(ATTSIM_ZERO_SHELL_AXIS));
}
