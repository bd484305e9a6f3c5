// attsim/sim/model_sets.hpp — the model sets attsim names, in telemetry order.
//
// StandardModels: the four conservative torques of the papers (the C API's attsim_sim_* and the default
// of Simulator). PassiveMagneticModels: the same four, then hysteresis rods (their flux densities are
// integrated states) and eddy-current damping (the C API's attsim_passive_sim_*). ClosedLoopModels: the
// standard four, then the command inputs of a flight-software loop (the C API built as
// attsim::firmware_closed_loop). Any other set is a
// ModelSet of models written to dynamics/model.hpp; nothing here needs to change for it.
#pragma once

#include "attsim/dynamics/model_set.hpp"
#include "attsim/torques/aerodynamic_drag.hpp"
#include "attsim/torques/commanded_dipole.hpp"
#include "attsim/torques/commanded_torque.hpp"
#include "attsim/torques/eddy_current_damping.hpp"
#include "attsim/torques/gravity_gradient.hpp"
#include "attsim/torques/hysteresis_rods.hpp"
#include "attsim/torques/induced_magnetization.hpp"
#include "attsim/torques/permanent_dipole.hpp"

namespace attsim {

/// Gravity gradient, permanent magnet, induced magnetization, drag.
template <typename T>
using StandardModels = ModelSet<T, GravityGradient<T>, PermanentDipole<T>, InducedMagnetization<T>, AerodynamicDrag<T>>;

/// The standard four, then a commanded dipole (magnetorquers) and a commanded body torque.
template <typename T>
using ClosedLoopModels = ModelSet<T, GravityGradient<T>, PermanentDipole<T>, InducedMagnetization<T>,
                                  AerodynamicDrag<T>, CommandedDipole<T>, CommandedTorque<T>>;

/// The standard four, then up to RodCapacity hysteresis rods and eddy-current damping.
template <typename T, int RodCapacity = default_rod_capacity>
using PassiveMagneticModels = ModelSet<T, GravityGradient<T>, PermanentDipole<T>, InducedMagnetization<T>,
                                       AerodynamicDrag<T>, HysteresisRods<T, RodCapacity>, EddyCurrentDamping<T>>;

}  // namespace attsim
