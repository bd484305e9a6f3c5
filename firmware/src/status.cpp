// status.cpp — names and messages of attsim::Status.
#include "attsim/core/status.hpp"

namespace attsim {

namespace {
struct StatusText {
  const char* name;
  const char* message;
};

// Indexed by the Status value; the static_assert below keeps the table and the enum in step.
constexpr StatusText kStatusText[] = {
    {"ok", "success"},
    {"non_finite_parameter", "a parameter is NaN or infinite"},
    {"non_positive_inertia", "a principal moment of inertia is not positive"},
    {"inertia_triangle_violated", "the principal moments violate the triangle inequality A + B >= C"},
    {"invalid_time_step", "the time step is not a positive finite number"},
    {"orbit_below_surface", "the orbit radius is below the Earth's equatorial radius"},
    {"non_positive_gravity_constant", "the gravitational parameter mu is not positive"},
    {"non_positive_field_radius", "the dipole field's reference radius is not positive"},
    {"invalid_initial_quaternion", "the initial quaternion is zero"},
    {"zero_shell_axis", "the induced-magnetization shell axis is the zero vector"},
    {"asymmetric_susceptibility", "the susceptibility tensor is not symmetric"},
    {"negative_drag_force", "the drag force is negative"},
    {"non_finite_state", "a step or a read-out would produce a non-finite value; nothing was changed"},
    {"null_argument", "a required pointer argument is null"},
    {"not_initialised", "the simulator has not been initialised successfully"},
    {"simulator_faulted", "a previous step failed; initialise the simulator again"},
    {"step_count_too_large", "the steps requested exceed the per-call limit or the tick counter's range"},
    {"energy_undefined", "the Jacobi integral is not defined for an inclined orbit with magnetic torques"},
};
static_assert(sizeof(kStatusText) / sizeof(kStatusText[0]) == static_cast<unsigned>(status_count),
              "every Status needs a name and a message");

bool in_range(Status s) noexcept {
  const int i = static_cast<int>(s);
  return i >= 0 && i < status_count;
}
}  // namespace

const char* status_name(Status s) noexcept {
  return in_range(s) ? kStatusText[static_cast<int>(s)].name : "unknown";
}

const char* status_message(Status s) noexcept {
  return in_range(s) ? kStatusText[static_cast<int>(s)].message : "unknown status code";
}

}  // namespace attsim
