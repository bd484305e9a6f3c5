// soak_run.hpp — a long fixed-step run of one simulator, watched at every step.
//
// The run advances one step per call (so the quaternion is checked after every step, not only at the
// end of a batch) and samples the Jacobi integral every `energy_every` steps. Quantities:
//   q_norm_error_max   max over all steps of | |q_OB| − 1 |, |q| evaluated in long double   [-]
//   energy_drift_max   max over the samples of |E − E0| / |E0|                              [-]
//   energy_drift_end   (E_end − E0) / |E0| at the last step                                  [-]
//   energy_envelope_max  max over the samples of |E_k − E0| / |E0| / energy_envelope<T>(k)   [-]
// Bound on | |q| − 1 | after the firmware's q / sqrt(q·q) in precision T (unit round-off u = ε/2):
// the computed q·q is within 4u of the exact one (four products, three additions), so its rounded
// square root is within 2u + u = 3u of |q|, and each quotient adds u. Hence | |q| − 1 | ≤ 4u = 2ε to
// first order; q_norm_bound<T>() allows a relative ε more for the second-order terms.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>

#include "attsim/sim/simulator.hpp"

namespace attsim::soak {

/// 2ε (1 + ε): the first-order bound of the file comment with room for its second-order terms.
template <typename T> constexpr long double q_norm_bound() {
  const long double eps = static_cast<long double>(std::numeric_limits<T>::epsilon());
  return 2.0L * eps * (1.0L + eps);
}

/// Envelope of |E_k − E0| / |E0| after k steps of the default satellite at dt = 0.1 s: ε (10^4 + k/4).
/// From measurement, not a proof (tests/soak/soak_test.cpp gives the figures and the margins).
template <typename T> constexpr long double energy_envelope(std::uint64_t k) {
  const long double eps = static_cast<long double>(std::numeric_limits<T>::epsilon());
  return eps * (1.0e4L + 0.25L * static_cast<long double>(k));
}

struct SoakResult {
  Status status = Status::ok;       //!< first error (ok when every step succeeded)
  std::uint64_t steps = 0;          //!< steps completed
  long double q_norm_error_max = 0;  //!< [-] max | |q| − 1 |
  long double energy0 = 0;          //!< [J] E at the start
  long double energy_drift_max = 0;  //!< [-] max |E − E0| / |E0| over the samples
  long double energy_drift_end = 0;  //!< [-] (E_end − E0) / |E0|
  long double energy_envelope_max = 0;  //!< [-] max over the samples of the drift over its envelope
  bool finite = true;               //!< every state and energy sample finite
  long double t_end = 0;            //!< [s] the simulator's time after the last step
  double seconds = 0;               //!< [s] wall time of the stepping (reported, never asserted)
};

/// Runs `steps` steps of the simulator set up from p, sampling E every `energy_every` steps.
template <typename T>
SoakResult run_soak(const SimulatorParams<T>& p, std::uint64_t steps, std::uint64_t energy_every) {
  SoakResult r;
  Simulator<T> sim;
  r.status = sim.init(p);
  if (r.status != Status::ok) return r;
  T e = T(0);
  r.status = sim.energy(e);
  if (r.status != Status::ok) return r;
  r.energy0 = static_cast<long double>(e);
  const long double scale = std::fabs(r.energy0);

  const auto start = std::chrono::steady_clock::now();
  for (std::uint64_t k = 1; k <= steps; ++k) {
    r.status = sim.step(1);
    if (r.status != Status::ok) break;
    r.steps = k;
    const Vec4<T> q = sim.q_OB();
    long double n2 = 0;
    for (int i = 0; i < 4; ++i) n2 += static_cast<long double>(q(i)) * static_cast<long double>(q(i));
    const long double err = std::fabs(std::sqrt(n2) - 1.0L);
    if (!(err <= r.q_norm_error_max)) r.q_norm_error_max = err;  // NaN sticks
    if (k % energy_every == 0 || k == steps) {
      r.status = sim.energy(e);
      if (r.status != Status::ok) break;
      const long double drift = (static_cast<long double>(e) - r.energy0) / scale;
      if (!std::isfinite(drift) || !all_finite(sim.state())) r.finite = false;
      if (!(std::fabs(drift) <= r.energy_drift_max)) r.energy_drift_max = std::fabs(drift);
      const long double ratio = std::fabs(drift) / energy_envelope<T>(k);
      if (!(ratio <= r.energy_envelope_max)) r.energy_envelope_max = ratio;  // NaN sticks
      r.energy_drift_end = drift;
    }
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.t_end = static_cast<long double>(sim.time());
  return r;
}

}  // namespace attsim::soak
