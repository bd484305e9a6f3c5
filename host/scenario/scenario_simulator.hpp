// scenario_simulator.hpp — the firmware simulator a scenario runs, and its initialisation.
//
// Two choices make four simulators, chosen here only (with_scenario_simulator): a scenario with
// hysteresis rods or eddy currents runs the passive-magnetic set, PassiveMagneticModels<T, kMaxRods>
// (the C API's attsim_passive_sim_*), any other the standard set; [field] model = "igrf" runs the field
// policy IgrfField<T, 13> (truncated at the scenario's degree), "dipole" the default DipoleField<T>.
// The parameters are rounded once to T (params_cast, rods_cast, eddy_cast, igrf_cast).
#pragma once

#include "attsim/field/igrf_field.hpp"
#include "attsim/sim/model_sets.hpp"
#include "attsim/sim/simulator.hpp"
#include "scenario/params_cast.hpp"
#include "scenario/scenario.hpp"

namespace attsim::host {

/// The passive-magnetic simulator in scalar T.
template <typename T> using PassiveSimulator = Simulator<T, PassiveMagneticModels<T, kMaxRods>>;
/// The IGRF field policy a scenario runs (degree 13, the scenario's degree by truncation).
template <typename T> using ScenarioIgrf = IgrfField<T, kMaxIgrfDegree>;
/// The standard set in the IGRF field.
template <typename T> using IgrfSimulator = Simulator<T, StandardModels<T>, ScenarioIgrf<T>>;
/// The passive-magnetic set in the IGRF field.
template <typename T> using IgrfPassiveSimulator = Simulator<T, PassiveMagneticModels<T, kMaxRods>, ScenarioIgrf<T>>;

/// A simulator type as a value (what with_scenario_simulator passes).
template <typename Sim> struct SimulatorTag {
  using type = Sim;  //!< the simulator
};

/// f(SimulatorTag<Sim>{}) with Sim the simulator scenario s runs in scalar T; returns f's result.
template <typename T, typename F> decltype(auto) with_scenario_simulator(const Scenario& s, F&& f) {
  if (s.field.is_igrf()) {
    if (s.passive.any()) return f(SimulatorTag<IgrfPassiveSimulator<T>>{});
    return f(SimulatorTag<IgrfSimulator<T>>{});
  }
  if (s.passive.any()) return f(SimulatorTag<PassiveSimulator<T>>{});
  return f(SimulatorTag<Simulator<T>>{});
}

/// Initialises a standard simulator from s.
template <typename T> Status init_from(Simulator<T>& sim, const Scenario& s) {
  return sim.init(params_cast<T>(s.params));
}

/// Initialises a passive-magnetic simulator from s, its rods and eddy-current tensor included.
template <typename T> Status init_from(PassiveSimulator<T>& sim, const Scenario& s) {
  return sim.init(params_cast<T>(s.params), rods_cast<T>(s.passive.rods), eddy_cast<T>(s.passive.eddy));
}

/// Initialises a standard simulator in the IGRF field from s.
template <typename T> Status init_from(IgrfSimulator<T>& sim, const Scenario& s) {
  return sim.init(params_cast<T>(s.params), igrf_cast<T>(s.field.igrf));
}

/// Initialises a passive-magnetic simulator in the IGRF field from s.
template <typename T> Status init_from(IgrfPassiveSimulator<T>& sim, const Scenario& s) {
  return sim.init(params_cast<T>(s.params), rods_cast<T>(s.passive.rods), eddy_cast<T>(s.passive.eddy),
                  igrf_cast<T>(s.field.igrf));
}

}  // namespace attsim::host
