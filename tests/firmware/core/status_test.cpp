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

// The C values are ABI: a caller compiled against an older attsim.h must read the same codes. The
// numbers below are the published ones, written out here so that a reordered list fails.
TEST(Status, EveryCValueAndNameIsThePublishedOne) {
  struct Row {
    attsim_status c;
    int value;
    const char* name;
  };
  const Row rows[] = {
      {ATTSIM_OK, 0, "ok"},
      {ATTSIM_NON_FINITE_PARAMETER, 1, "non_finite_parameter"},
      {ATTSIM_NON_POSITIVE_INERTIA, 2, "non_positive_inertia"},
      {ATTSIM_INERTIA_TRIANGLE_VIOLATED, 3, "inertia_triangle_violated"},
      {ATTSIM_INVALID_TIME_STEP, 4, "invalid_time_step"},
      {ATTSIM_ORBIT_BELOW_SURFACE, 5, "orbit_below_surface"},
      {ATTSIM_NON_POSITIVE_GRAVITY_CONSTANT, 6, "non_positive_gravity_constant"},
      {ATTSIM_NON_POSITIVE_FIELD_RADIUS, 7, "non_positive_field_radius"},
      {ATTSIM_INVALID_INITIAL_QUATERNION, 8, "invalid_initial_quaternion"},
      {ATTSIM_ZERO_SHELL_AXIS, 9, "zero_shell_axis"},
      {ATTSIM_ASYMMETRIC_SUSCEPTIBILITY, 10, "asymmetric_susceptibility"},
      {ATTSIM_NEGATIVE_DRAG_FORCE, 11, "negative_drag_force"},
      {ATTSIM_NON_FINITE_STATE, 12, "non_finite_state"},
      {ATTSIM_NULL_ARGUMENT, 13, "null_argument"},
      {ATTSIM_NOT_INITIALISED, 14, "not_initialised"},
      {ATTSIM_SIMULATOR_FAULTED, 15, "simulator_faulted"},
      {ATTSIM_STEP_COUNT_TOO_LARGE, 16, "step_count_too_large"},
      {ATTSIM_ENERGY_UNDEFINED, 17, "energy_undefined"},
  };
  for (const Row& r : rows) {
    LONGS_EQUAL(r.value, static_cast<int>(r.c));
    STRCMP_EQUAL(r.name, attsim_status_name(r.c));
    STRCMP_EQUAL(r.name, attsim::status_name(static_cast<attsim::Status>(r.value)));
  }
  // A status added at the end gets the next value; one added in the middle would shift these.
  CHECK(attsim::status_count >= static_cast<int>(sizeof rows / sizeof rows[0]));
}
