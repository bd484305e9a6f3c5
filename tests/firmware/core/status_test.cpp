// status_test.cpp — every status: its value in the C and C++ enums, its name, and the name back to the value.
// This program uses the passive-magnetic models (HysteresisRods::validate in the group's setup), so it links
// their statuses' names too (core/status.hpp).
#include <cctype>
#include <cstring>

#include "attsim/core/status.hpp"
#include "attsim/attsim.h"
#include "attsim/torques/hysteresis_rods.hpp"

#include "CppUTest/TestHarness.h"

namespace {

// The published codes: C enumerator, C++ enumerator and name. The values are part of the C ABI, so a
// reordering of the list must fail here. A status added later is covered by the loops below.
struct Code {
  attsim_status c;
  attsim::Status cpp;
  const char* name;
};

const Code kCodes[] = {
    {ATTSIM_OK, attsim::Status::ok, "ok"},
    {ATTSIM_NON_FINITE_PARAMETER, attsim::Status::non_finite_parameter, "non_finite_parameter"},
    {ATTSIM_NON_POSITIVE_INERTIA, attsim::Status::non_positive_inertia, "non_positive_inertia"},
    {ATTSIM_INERTIA_TRIANGLE_VIOLATED, attsim::Status::inertia_triangle_violated, "inertia_triangle_violated"},
    {ATTSIM_INVALID_TIME_STEP, attsim::Status::invalid_time_step, "invalid_time_step"},
    {ATTSIM_ORBIT_BELOW_SURFACE, attsim::Status::orbit_below_surface, "orbit_below_surface"},
    {ATTSIM_NON_POSITIVE_GRAVITY_CONSTANT, attsim::Status::non_positive_gravity_constant, "non_positive_gravity_constant"},
    {ATTSIM_NON_POSITIVE_FIELD_RADIUS, attsim::Status::non_positive_field_radius, "non_positive_field_radius"},
    {ATTSIM_INVALID_INITIAL_QUATERNION, attsim::Status::invalid_initial_quaternion, "invalid_initial_quaternion"},
    {ATTSIM_ZERO_SHELL_AXIS, attsim::Status::zero_shell_axis, "zero_shell_axis"},
    {ATTSIM_ASYMMETRIC_SUSCEPTIBILITY, attsim::Status::asymmetric_susceptibility, "asymmetric_susceptibility"},
    {ATTSIM_NEGATIVE_DRAG_FORCE, attsim::Status::negative_drag_force, "negative_drag_force"},
    {ATTSIM_NON_FINITE_STATE, attsim::Status::non_finite_state, "non_finite_state"},
    {ATTSIM_NULL_ARGUMENT, attsim::Status::null_argument, "null_argument"},
    {ATTSIM_NOT_INITIALISED, attsim::Status::not_initialised, "not_initialised"},
    {ATTSIM_SIMULATOR_FAULTED, attsim::Status::simulator_faulted, "simulator_faulted"},
    {ATTSIM_STEP_COUNT_TOO_LARGE, attsim::Status::step_count_too_large, "step_count_too_large"},
    {ATTSIM_ENERGY_UNDEFINED, attsim::Status::energy_undefined, "energy_undefined"},
    {ATTSIM_EPOCH_OUT_OF_RANGE, attsim::Status::epoch_out_of_range, "epoch_out_of_range"},
    {ATTSIM_ZERO_ROD_AXIS, attsim::Status::zero_rod_axis, "zero_rod_axis"},
    {ATTSIM_NON_POSITIVE_ROD_VOLUME, attsim::Status::non_positive_rod_volume, "non_positive_rod_volume"},
    {ATTSIM_NON_POSITIVE_ROD_COERCIVITY, attsim::Status::non_positive_rod_coercivity, "non_positive_rod_coercivity"},
    {ATTSIM_NON_POSITIVE_ROD_SATURATION, attsim::Status::non_positive_rod_saturation, "non_positive_rod_saturation"},
    {ATTSIM_INVALID_ROD_REMANENCE, attsim::Status::invalid_rod_remanence, "invalid_rod_remanence"},
    {ATTSIM_ROD_FLUX_DENSITY_OUT_OF_RANGE, attsim::Status::rod_flux_density_out_of_range, "rod_flux_density_out_of_range"},
    {ATTSIM_TOO_MANY_RODS, attsim::Status::too_many_rods, "too_many_rods"},
    {ATTSIM_ASYMMETRIC_EDDY_TENSOR, attsim::Status::asymmetric_eddy_tensor, "asymmetric_eddy_tensor"},
    {ATTSIM_INDEFINITE_EDDY_TENSOR, attsim::Status::indefinite_eddy_tensor, "indefinite_eddy_tensor"},
};

// The value whose name is `name`, searching every status through status_name; −1 if none.
int value_named(const char* name) {
  for (int i = 0; i < attsim::status_count; ++i)
    if (std::strcmp(attsim::status_name(static_cast<attsim::Status>(i)), name) == 0) return i;
  return -1;
}

}  // namespace

TEST_GROUP(Status) {
  void setup() override { CHECK(attsim::HysteresisRods<double>{}.validate() == attsim::Status::ok); }
};

TEST(Status, EveryPublishedCodeHasItsValueAndNameInBothLanguages) {
  CHECK(attsim::status_count >= static_cast<int>(sizeof(kCodes) / sizeof(kCodes[0])));
  int expected_value = 0;
  for (const Code& k : kCodes) {
    LONGS_EQUAL(expected_value, static_cast<int>(k.c));  // consecutive from 0, in this order
    LONGS_EQUAL(static_cast<int>(k.c), static_cast<int>(k.cpp));
    STRCMP_EQUAL(k.name, attsim::status_name(k.cpp));
    STRCMP_EQUAL(k.name, attsim_status_name(k.c));
    LONGS_EQUAL(expected_value, value_named(k.name));  // and back from the name
    ++expected_value;
  }
}

TEST(Status, EveryCodeHasADistinctLowerCaseNameThatLeadsBackToIt) {
  for (int i = 0; i < attsim::status_count; ++i) {
    const char* a = attsim::status_name(static_cast<attsim::Status>(i));
    CHECK(std::strlen(a) > 0);
    STRCMP_EQUAL(a, attsim_status_name(static_cast<attsim_status>(i)));
    CHECK(std::strcmp("unknown", a) != 0);
    for (const char* p = a; *p != '\0'; ++p) CHECK(std::islower(static_cast<unsigned char>(*p)) || *p == '_');
    LONGS_EQUAL(i, value_named(a));  // distinct: the first value with this name is i itself
  }
}

TEST(Status, OutOfRangeValuesAreNamedUnknown) {
  STRCMP_EQUAL("unknown", attsim::status_name(static_cast<attsim::Status>(attsim::status_count)));
  STRCMP_EQUAL("unknown", attsim::status_name(static_cast<attsim::Status>(-1)));
  STRCMP_EQUAL("unknown", attsim_status_name(static_cast<attsim_status>(attsim::status_count)));
  STRCMP_EQUAL("unknown", attsim_status_name(static_cast<attsim_status>(-1)));
}
