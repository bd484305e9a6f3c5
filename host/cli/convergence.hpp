// convergence.hpp — the firmware RK4 at dt, dt/2, …, dt/2^K against one reference: the observed order.
//
// For each step the max attitude error over the report times is taken; the observed order between
// successive steps is log2(e_k / e_{k+1}), which tends to 4 for RK4 while truncation dominates. Once
// the error nears the round-off floor the ratio means nothing: a halving is flagged `above_floor`
// only when both errors exceed 10× the floor estimate eps_T · N (N steps; rounding errors of a
// renormalised quaternion grow about linearly with N) and 10× the reference self-check.
#pragma once

#include <vector>

#include "cli/comparison.hpp"
#include "scenario/scenario.hpp"

namespace attsim::cli {

struct Convergence {
  host::Scalar scalar = host::Scalar::float64;  //!< firmware scalar of the runs
  std::vector<double> dt;                       //!< [s] steps, halving
  std::vector<double> max_angle_error_rad;      //!< [rad] per step
  std::vector<double> max_rate_error_rad_s;     //!< [rad/s] per step
  std::vector<double> roundoff_floor_rad;       //!< [rad] eps_T · N per step
  std::vector<double> wall_time_s;              //!< [s] per firmware run
  std::vector<double> order;                    //!< per halving (K values)
  std::vector<bool> above_floor;                //!< per halving: both errors well above the floors
  ReferenceCheck reference;                     //!< the reference's self-check
  Status status = Status::ok;                   //!< ok, or why a firmware run stopped
  double failed_dt = 0;                         //!< [s] the step whose run stopped
  bool interrupted = false;                     //!< a signal stopped a run (interrupt.hpp); the rest were not run
};

/// Runs s at s.params.dt / 2^k for k = 0 … halvings in `scalar`, all against one checked reference.
Convergence converge_scenario(const host::Scenario& s, int halvings, host::Scalar scalar,
                              const reference::ReferenceOptions& options = {});

}  // namespace attsim::cli
