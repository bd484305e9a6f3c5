// attsim/sim/standard_models.hpp — the four conservative torques of the papers, the set every other named
// set starts with (telemetry order: gravity gradient, permanent magnet, induced magnetization, drag).
//
// StandardModels is the default of Simulator and the C API's attsim_sim_* set. StandardModelsPlus<T,
// More...> is the same four followed by further models (sim/closed_loop_models.hpp,
// sim/passive_magnetic_models.hpp), so the four are written here only.
#pragma once

#include "attsim/dynamics/model_set.hpp"
#include "attsim/torques/aerodynamic_drag.hpp"
#include "attsim/torques/gravity_gradient.hpp"
#include "attsim/torques/induced_magnetization.hpp"
#include "attsim/torques/permanent_dipole.hpp"

namespace attsim {

/// Gravity gradient, permanent magnet, induced magnetization, drag, then the models More.
template <typename T, typename... More>
using StandardModelsPlus =
    ModelSet<T, GravityGradient<T>, PermanentDipole<T>, InducedMagnetization<T>, AerodynamicDrag<T>, More...>;

/// Gravity gradient, permanent magnet, induced magnetization, drag.
template <typename T> using StandardModels = StandardModelsPlus<T>;

}  // namespace attsim
