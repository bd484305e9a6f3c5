// status.cpp — names of attsim::Status (the English sentences are the host's: host/src/status_message.hpp).
// The names of the passive-magnetic models' statuses live in status_passive.cpp, which only a program
// using those models links (their validate() refers to it): status_name finds them through a weak
// reference, and a program with the standard models alone carries none of their text.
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
};
static_assert(sizeof(kStatusName) / sizeof(kStatusName[0]) == static_cast<unsigned>(detail::first_passive_status),
              "every Status before the passive-magnetic ones needs a name here");

bool in_range(Status s) noexcept {
  const int i = static_cast<int>(s);
  return i >= 0 && i < status_count;
}
}  // namespace

const char* status_name(Status s) noexcept {
  if (!in_range(s)) return "unknown";
  const int i = static_cast<int>(s);
  if (i < detail::first_passive_status) return kStatusName[i];
  return &detail::passive_status_name != nullptr ? detail::passive_status_name(s) : "unknown";
}

}  // namespace attsim
