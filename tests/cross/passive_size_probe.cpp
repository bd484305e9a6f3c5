// passive_size_probe.cpp — sizeof the passive-magnetic simulator of the C API and its parts, read off the
// target's object file like simulator_size_probe.cpp. Compiled for the target only; never linked.
#include "attsim/attsim.h"
#include "attsim/sim/passive_magnetic_models.hpp"
#include "attsim/sim/simulator.hpp"

#ifndef ATTSIM_PROBE_SCALAR
#error "define ATTSIM_PROBE_SCALAR (float or double)"
#endif

using S = ATTSIM_PROBE_SCALAR;
using Set = attsim::PassiveMagneticModels<S, ATTSIM_ROD_CAPACITY>;
using Sim = attsim::Simulator<S, Set>;

extern "C" {
Sim attsim_probe_simulator;                                   //!< the whole instance
Sim::Dynamics attsim_probe_dynamics;                          //!< right-hand side and its parameters
Set attsim_probe_model_set;                                   //!< the six models
attsim::HysteresisRods<S, ATTSIM_ROD_CAPACITY> attsim_probe_rods;  //!< rods with their coefficients
attsim::EddyCurrentDamping<S> attsim_probe_eddy;              //!< eddy-current tensor
attsim::Rk4<Sim::State> attsim_probe_rk4;                     //!< RK4 stage buffers
Sim::State attsim_probe_state;                                //!< one state vector
}
