// attsim/sim/passive_magnetic_models.hpp — passive magnetic stabilisation: the standard four, then
// hysteresis rods (their flux densities integrated states) and eddy-current damping (the C API's
// attsim_passive_sim_*, with the rod capacity ATTSIM_ROD_CAPACITY).
#pragma once

#include "attsim/sim/standard_models.hpp"
#include "attsim/torques/eddy_current_damping.hpp"
#include "attsim/torques/hysteresis_rods.hpp"

namespace attsim {

/// The standard four, then up to RodCapacity hysteresis rods and eddy-current damping.
template <typename T, int RodCapacity = default_rod_capacity>
using PassiveMagneticModels = StandardModelsPlus<T, HysteresisRods<T, RodCapacity>, EddyCurrentDamping<T>>;

}  // namespace attsim
