// attsim/equilibria/verification.hpp — the firmware's own RK4 run from a perturbed equilibrium.
//
// Start: C_OB = C0 exp(δ n^) with n = (1, 1, 1)/√3 and δ = `perturbation` [rad], at rest in the orbital
// frame (ω_rel = 0). attsim::Simulator<double> integrates `orbits` orbits with a step of at most 1/1000
// orbit and 1/100 of the fastest linear mode's period; the deviation is the rotation angle of C0ᵀ C_OB(t),
// sampled about 4000 times. Verdicts:
//   linearly stable    → the deviation must stay below `bound`, else a contradiction;
//   linearly unstable  → the deviation should exceed `bound`; if it does not although the linear growth
//                        factor exp(max Re λ · t_end) · δ exceeds 10 · bound, a contradiction; with a
//                        weaker predicted growth the run cannot tell (inconclusive);
//   undetermined       → reported, no verdict.
#pragma once

#include <cstdint>

#include "attsim/equilibria/equilibrium.hpp"
#include "attsim/sim/simulator_params.hpp"

namespace attsim::equilibria {

struct VerifyOptions {
  double perturbation = 1e-3;  //!< [rad] initial attitude offset δ
  double orbits = 20.0;        //!< [-] length of the run in orbital periods
  double bound = 0.05;         //!< [rad] deviation separating "bounded" from "growing"
};

/// What the run showed.
enum class VerifyVerdict {
  bounded,       //!< stayed below the bound, as a stable equilibrium should
  grew,          //!< exceeded the bound, as an unstable one should
  inconclusive,  //!< weak predicted growth or undetermined stability: no verdict
  contradiction  //!< the run contradicts the linear classification
};

/// "bounded", "grew", "inconclusive" or "contradiction".
const char* to_string(VerifyVerdict v);

struct VerifyResult {
  double max_deviation = 0.0;       //!< [rad] largest rotation angle from the equilibrium over the run
  double dt = 0.0;                  //!< [s] step used
  std::uint64_t steps = 0;          //!< [-] RK4 steps taken
  double predicted_growth = 1.0;    //!< [-] exp(max Re λ · t_end) of the linearisation
  VerifyVerdict verdict = VerifyVerdict::inconclusive;  //!< the comparison with the classification
};

/// Runs the firmware from the perturbed equilibrium e of p (throws EquilibriaError if the simulator
/// rejects the parameters or a step fails).
VerifyResult verify_equilibrium(const attsim::SimulatorParams<double>& p, const Equilibrium& e,
                                const VerifyOptions& options = {});

}  // namespace attsim::equilibria
