// scenario_simulator.hpp — the firmware simulator a scenario runs, and its initialisation.
//
// A scenario with hysteresis rods or eddy currents runs the passive-magnetic set,
// Simulator<T, PassiveMagneticModels<T, kMaxRods>> (the C API's attsim_passive_sim_*), any other the
// standard set, Simulator<T>. The parameters are rounded once to T (params_cast, rods_cast, eddy_cast).
#pragma once

#include "attsim/sim/model_sets.hpp"
#include "attsim/sim/simulator.hpp"
#include "scenario/params_cast.hpp"
#include "scenario/scenario.hpp"

namespace attsim::host {

/// The passive-magnetic simulator in scalar T.
template <typename T> using PassiveSimulator = Simulator<T, PassiveMagneticModels<T, kMaxRods>>;

/// Initialises a standard simulator from s.
template <typename T> Status init_from(Simulator<T>& sim, const Scenario& s) {
  return sim.init(params_cast<T>(s.params));
}

/// Initialises a passive-magnetic simulator from s, its rods and eddy-current tensor included.
template <typename T> Status init_from(PassiveSimulator<T>& sim, const Scenario& s) {
  return sim.init(params_cast<T>(s.params), rods_cast<T>(s.passive.rods), eddy_cast<T>(s.passive.eddy));
}

}  // namespace attsim::host
