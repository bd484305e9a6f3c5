// convergence.cpp — see convergence.hpp.
#include "cli/convergence.hpp"

#include <cmath>
#include <limits>

namespace attsim::cli {

Convergence converge_scenario(const host::Scenario& s, int halvings, host::Scalar scalar,
                              const reference::ReferenceOptions& options) {
  Convergence c;
  c.scalar = scalar;
  const reference::ReferenceRun ref = checked_reference(s, options, c.reference);
  const double eps = scalar == host::Scalar::float32 ? double(std::numeric_limits<float>::epsilon())
                                                     : std::numeric_limits<double>::epsilon();
  host::Scenario run = s;
  for (int k = 0; k <= halvings; ++k) {
    run.params.dt = std::ldexp(s.params.dt, -k);
    const FirmwareErrors e =
        scalar == host::Scalar::float32 ? firmware_errors<float>(run, ref) : firmware_errors<double>(run, ref);
    if (e.interrupted) {
      c.interrupted = true;
      return c;
    }
    if (e.status != Status::ok) {
      c.status = e.status;
      c.failed_dt = run.params.dt;
      return c;
    }
    c.dt.push_back(run.params.dt);
    c.max_angle_error_rad.push_back(e.max_angle_error_rad);
    c.max_rate_error_rad_s.push_back(e.max_rate_error_rad_s);
    c.roundoff_floor_rad.push_back(eps * static_cast<double>(host::total_steps(run)));
    c.wall_time_s.push_back(e.wall_time_s);
  }
  for (std::size_t k = 0; k + 1 < c.dt.size(); ++k) {
    const double e0 = c.max_angle_error_rad[k], e1 = c.max_angle_error_rad[k + 1];
    c.order.push_back(std::log2(e0 / e1));
    const double floor0 = 10 * std::fmax(c.roundoff_floor_rad[k], c.reference.self_check_angle_rad);
    const double floor1 = 10 * std::fmax(c.roundoff_floor_rad[k + 1], c.reference.self_check_angle_rad);
    c.above_floor.push_back(e0 > floor0 && e1 > floor1);
  }
  return c;
}

}  // namespace attsim::cli
