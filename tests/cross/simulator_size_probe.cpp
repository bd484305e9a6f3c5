// simulator_size_probe.cpp — one object of each part of attsim::Simulator<T>, so that the size of a
// simulator instance and its breakdown can be read off the target's object file (`nm -S`: a symbol's
// size is sizeof its type). Compiled for the target only; never linked into an image.
#include "attsim/sim/closed_loop_models.hpp"
#include "attsim/sim/simulator.hpp"

#ifndef ATTSIM_PROBE_SCALAR
#error "define ATTSIM_PROBE_SCALAR (float or double)"
#endif

using S = ATTSIM_PROBE_SCALAR;
#if defined(ATTSIM_PROBE_CLOSED_LOOP)
using Sim = attsim::Simulator<S, attsim::ClosedLoopModels<S>>;  // attsim::firmware_closed_loop
#else
using Sim = attsim::Simulator<S>;
#endif

extern "C" {
Sim attsim_probe_simulator;                                   //!< the whole instance
Sim::Dynamics attsim_probe_dynamics;                          //!< right-hand side and its parameters
Sim::ModelSetType attsim_probe_torque_set;                    //!< the torque models of the set
attsim::InducedMagnetization<S> attsim_probe_induced;         //!< largest torque model (K tensor)
attsim::DipoleField<S> attsim_probe_field;                    //!< field on the orbit
attsim::CircularOrbit<S> attsim_probe_orbit;                  //!< orbit parameters
attsim::Rk4<attsim::StateVector<S>> attsim_probe_rk4;         //!< RK4 stage buffers
attsim::StateVector<S> attsim_probe_state;                    //!< one state vector (x_, x_next_)
attsim::TickClock<S> attsim_probe_clock;                      //!< time keeping
}

// The IGRF configurations' state: the C API storage of the model and of the simulator (attsim/attsim_igrf.h).
#include "attsim/attsim_igrf.h"

template <typename T> struct IgrfStorage;
template <> struct IgrfStorage<float> { using type = attsim_igrf_f; };
template <> struct IgrfStorage<double> { using type = attsim_igrf_d; };

template <typename T> struct IgrfSimStorage;
template <> struct IgrfSimStorage<float> { using type = attsim_igrf_sim_f; };
template <> struct IgrfSimStorage<double> { using type = attsim_igrf_sim_d; };

extern "C" {
IgrfStorage<S>::type attsim_probe_igrf13;         //!< IGRF-14 degree 13 in its C API storage
IgrfSimStorage<S>::type attsim_probe_igrf13_sim;  //!< the simulator in IGRF-14 in its C API storage
}
