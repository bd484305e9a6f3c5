// reference_propagator.hpp — the high-accuracy reference: ReferenceModel integrated by Boost.Odeint.
//
// Method: Runge–Kutta–Fehlberg 7(8) with step-size control (odeint's controlled_runge_kutta), in long
// double (64-bit mantissa), absolute = relative tolerance on the scaled state (every component is of
// order one, see reference_model.hpp). States at the report times come from integrate_times, which
// ends a step exactly on each report time. Its own accuracy is not assumed: compare/converge rerun it
// at a 100× tighter tolerance (the self-check) and report the difference.
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include "attsim/core/types.hpp"
#include "attsim/field/igrf_field.hpp"
#include "attsim/sim/simulator_params.hpp"
#include "attsim/torques/eddy_current_damping.hpp"
#include "attsim/torques/hysteresis_rods.hpp"

namespace attsim::host::reference {

using Real = long double;  //!< the reference's scalar

// The default tolerance 1e-16 and its self-check at 1e-18 need at least the x87 format's 64-bit mantissa
// (eps 1.1e-19); where long double is narrower (it is double on armhf and with MSVC), refuse to build.
static_assert(std::numeric_limits<Real>::digits >= 64,
              "attsim reference: long double must have a 64-bit (or wider) mantissa, as on x86-64 Linux");

/// Tolerances and limits of a reference run.
struct ReferenceOptions {
  Real tolerance = 1e-16L;          //!< absolute = relative error per step, scaled state
  Real initial_step = 0.1L;         //!< [s] first trial step (the controller adapts it)
};

/// The reference state at one report time.
struct ReferenceSample {
  Real t = 0;                       //!< [s]
  Mat3<Real> C_OB;                  //!< [-] direction cosines as integrated (v_O = C_OB v_B)
  Vec3<Real> omega_BN_B;            //!< [rad/s] absolute rate, body axes
  Real energy = 0;                  //!< [J] Jacobi integral (meaningful when energy_defined); with rods
                                    //!< or eddy currents, the conservative torques' part of it
  std::array<Real, default_rod_capacity> rod_B{};  //!< [T] flux density of each rod (the first ReferenceRun::n_rods)
};

/// A reference run at the report times.
struct ReferenceRun {
  std::vector<ReferenceSample> samples;  //!< one per requested time, in order
  bool energy_defined = false;           //!< E is a first integral of this model
  std::size_t n_rods = 0;                //!< hysteresis rods in the model
  std::size_t steps = 0;                 //!< accepted steps
  std::size_t evaluations = 0;           //!< right-hand side evaluations
  Real max_orthonormality_error = 0;     //!< max over samples of max |C Cᵀ − I|
  double wall_time_s = 0;                //!< [s] wall-clock time of the integration
};

/// A command of a closed loop, held from time t on until the next one (zero-order hold).
struct ReferenceCommand {
  Real t = 0;                            //!< [s] when it takes effect
  Vec3<Real> m_B = Vec3<Real>::Zero();   //!< [A m^2] commanded dipole, body axes (torque m_B × B_B)
  Vec3<Real> tau_B = Vec3<Real>::Zero(); //!< [N m] commanded external torque, body axes
};

/// The reference model of p driven by piecewise-constant commands (ascending t, >= p.t0; none before the
/// first): the integration starts at p.t0 and restarts at each command's time from the state reached
/// there, so no step straddles a change. Sampled at `times` (absolute, ascending, >= p.t0, [s]) as
/// propagate_reference.
ReferenceRun propagate_reference_commanded(const SimulatorParams<double>& p, const std::vector<ReferenceCommand>& commands,
                                           const std::vector<Real>& times, const ReferenceOptions& options = {});

/// Integrates the reference model of p from its initial state at t = p.t0 and samples it at `times`
/// (absolute, ascending, >= p.t0, [s]); the field's argument of latitude is u0 + ω0 t at absolute t.
ReferenceRun propagate_reference(const SimulatorParams<double>& p, const std::vector<Real>& times,
                                 const ReferenceOptions& options = {});

/// The same with hysteresis rods and eddy-current damping (their parameters read as plain numbers; the
/// rods' initial flux as the firmware defines it: B(0) when given, else the limb of the initial sign of Ḣ).
ReferenceRun propagate_reference(const SimulatorParams<double>& p, const HysteresisRods<double>& rods,
                                 const EddyCurrentDamping<double>& eddy, const std::vector<Real>& times,
                                 const ReferenceOptions& options = {});

/// The same in the IGRF-14 field of igrf (its epoch, RAAN, Earth angle at t = 0 and degree), evaluated by
/// the reference's own code (reference_igrf.hpp); igrf null is the aligned dipole of p.field.
ReferenceRun propagate_reference(const SimulatorParams<double>& p, const HysteresisRods<double>& rods,
                                 const EddyCurrentDamping<double>& eddy, const IgrfFieldParams<double>* igrf,
                                 const std::vector<Real>& times, const ReferenceOptions& options = {});

template <typename R> struct ReferenceModel;

/// Integrates `model` from the state s0 at t = t0 [s] (layout of reference_model.hpp's State) and samples
/// it at `times` (absolute, ascending, >= t0, [s]).
ReferenceRun propagate_reference(const ReferenceModel<Real>& model, const std::array<Real, 20>& s0, Real t0,
                                 const std::vector<Real>& times, const ReferenceOptions& options = {});

}  // namespace attsim::host::reference
