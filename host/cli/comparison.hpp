// comparison.hpp — the firmware RK4 (double and float) against the reference over a scenario.
//
// Every figure is taken at the report times t_k = k · output_every (k = 0 … duration/output_every)
// of the scenario. The firmware runs are exactly what `attsim simulate` runs; the reference runs twice,
// at its tolerance and 100× tighter (the self-check: the difference between the two bounds the
// reference's own error at the looser tolerance, which is the one compared against).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "attsim/core/status.hpp"
#include "reference/reference_propagator.hpp"
#include "scenario/scenario.hpp"

namespace attsim::cli {

namespace reference = host::reference;

/// A firmware run's errors against the reference.
struct FirmwareErrors {
  Status status = Status::ok;                 //!< ok, or why the run stopped (errors then cover the reports done)
  bool interrupted = false;                   //!< a signal stopped the run (interrupt.hpp)
  double max_angle_error_rad = 0;             //!< [rad] max attitude error angle
  double rms_angle_error_rad = 0;             //!< [rad] RMS of the attitude error angle over the reports
  double max_rate_error_rad_s = 0;            //!< [rad/s] max |omega_BN_B − reference|
  double max_quaternion_norm_error = 0;       //!< [-] max ||q| − 1|
  std::optional<double> energy_relative_drift;  //!< [-] max |E − E0| / |E0|, when E is defined
  double wall_time_s = 0;                     //!< [s]
  std::uint64_t steps = 0;                    //!< steps taken
  std::vector<double> angle_error_rad;        //!< [rad] per report
  std::vector<double> rate_error_rad_s;       //!< [rad/s] per report
};

/// The reference's own accuracy, shown rather than assumed.
struct ReferenceCheck {
  double tolerance = 0;                       //!< per-step tolerance of the run compared against
  double self_check_angle_rad = 0;            //!< [rad] max angle between the runs at tol and tol/100
  double self_check_rate_rad_s = 0;           //!< [rad/s] max rate difference between them
  double max_orthonormality_error = 0;        //!< [-] max |C Cᵀ − I| over both runs
  std::optional<double> energy_relative_drift;  //!< [-] max |E − E0| / |E0| of the tight run
  double wall_time_s = 0;                     //!< [s] the run at tol
  double tight_wall_time_s = 0;               //!< [s] the run at tol/100
  std::size_t steps = 0;                      //!< accepted steps at tol
  std::size_t tight_steps = 0;                //!< accepted steps at tol/100
  std::vector<double> self_check_angle_series;  //!< [rad] per report
};

/// The report times [s] of a scenario: t0 + k · output_every (absolute, as the simulator's clock).
std::vector<reference::Real> report_times(const host::Scenario& s);

/// Runs the reference at options.tolerance and options.tolerance / 100; `check` gets the comparison of
/// the two, and the looser run is returned (the one the firmware is compared against).
reference::ReferenceRun checked_reference(const host::Scenario& s, const reference::ReferenceOptions& options,
                                          ReferenceCheck& check);

/// The firmware run in scalar T over s against `ref` (sampled at report_times(s)).
template <typename T> FirmwareErrors firmware_errors(const host::Scenario& s, const reference::ReferenceRun& ref);

/// The float floor over s against `ref`: the firmware's float right-hand side (parameters rounded to
/// float as the firmware rounds them, stage states and times rounded to float for each evaluation),
/// with the state, the RK4 update and time carried in long double. No float state update can do
/// better than the rounding of the right-hand side itself, so this is how far float can get.
FirmwareErrors float_floor_errors(const host::Scenario& s, const reference::ReferenceRun& ref);

/// All of it: double and float runs, the float floor and the checked reference.
struct Comparison {
  std::vector<double> t;        //!< [s] report times
  FirmwareErrors double_run;    //!< the firmware in double
  FirmwareErrors float_run;     //!< the firmware in float
  FirmwareErrors float_floor;   //!< float right-hand side, long double state and update
  ReferenceCheck reference;     //!< the reference's self-check
};

/// Compares the firmware in both scalars with the reference over s; after an interrupted run the
/// later ones (double, float, float floor, in that order) are not started.
Comparison compare_scenario(const host::Scenario& s, const reference::ReferenceOptions& options = {});

}  // namespace attsim::cli
