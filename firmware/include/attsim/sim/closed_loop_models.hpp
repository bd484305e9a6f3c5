// attsim/sim/closed_loop_models.hpp — the plant a flight-software loop closes around: the standard four,
// then a commanded dipole (magnetorquers) and a commanded body torque (the C API built as
// attsim::firmware_closed_loop; Simulator::set_command_dipole and set_command_torque).
#pragma once

#include "attsim/sim/standard_models.hpp"
#include "attsim/torques/commanded_dipole.hpp"
#include "attsim/torques/commanded_torque.hpp"

namespace attsim {

/// The standard four, then a commanded dipole and a commanded body torque.
template <typename T> using ClosedLoopModels = StandardModelsPlus<T, CommandedDipole<T>, CommandedTorque<T>>;

}  // namespace attsim
