// status.cpp — names of attsim::Status (the English sentences are the host's: host/src/status_message.hpp).
#include "attsim/core/status.hpp"

namespace attsim {

namespace {
// Indexed by the Status value; the static_assert below keeps the table and the enum in step.
constexpr const char* kStatusName[] = {
    "ok",
    "non_finite_parameter",
    "non_positive_inertia",
    "inertia_triangle_violated",
    "invalid_time_step",
    "orbit_below_surface",
    "non_positive_gravity_constant",
    "non_positive_field_radius",
    "invalid_initial_quaternion",
    "zero_shell_axis",
    "asymmetric_susceptibility",
    "negative_drag_force",
    "non_finite_state",
    "null_argument",
    "not_initialised",
    "simulator_faulted",
    "step_count_too_large",
    "energy_undefined",
    "epoch_out_of_range",
};
static_assert(sizeof(kStatusName) / sizeof(kStatusName[0]) == static_cast<unsigned>(status_count),
              "every Status needs a name");

bool in_range(Status s) noexcept {
  const int i = static_cast<int>(s);
  return i >= 0 && i < status_count;
}
}  // namespace

const char* status_name(Status s) noexcept {
  return in_range(s) ? kStatusName[static_cast<int>(s)] : "unknown";
}

}  // namespace attsim
