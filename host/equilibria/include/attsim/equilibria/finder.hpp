// attsim/equilibria/finder.hpp — every relative equilibrium of a parameter set, by Newton's method on SO(3).
//
// Method: Newton's method for ∇V = 0 in the body-axis rotation chart C_OB exp(φ^) (potential.hpp), from
// `starts` attitudes spread evenly over SO(3) (so3.hpp), each step's component along every Hessian
// eigenvector limited to `max_step`. Converged points closer than `duplicate_angle` are one equilibrium.
// Where the Hessian has one weak direction (a near-degenerate family), the valley along it is followed
// and Newton run wherever the gradient along it changes sign. Completeness is checked with Morse theory: on SO(3)
// the alternating sum over critical points of (−1)^(Morse index) is the Euler characteristic, 0, so a
// missed equilibrium shows up as a non-zero sum; the start count is then doubled (up to `max_starts`).
// A critical point whose Hessian is singular is tested for isolation by stepping along the null direction
// and re-converging across it: if the gradient stays zero, the point lies on a non-isolated family, which
// is traced, reported in `degenerate` and not counted.
#pragma once

#include "attsim/equilibria/equilibrium.hpp"
#include "attsim/sim/simulator_params.hpp"

namespace attsim::equilibria {

struct FinderOptions {
  int starts = 512;                     //!< [-] first round of Newton starts
  int max_starts = 8192;                //!< [-] limit of the doubling when the Morse check fails
  int max_iterations = 100;             //!< [-] Newton iterations per start
  double max_step = 0.5;                //!< [rad] longest Newton step along each Hessian eigenvector
  double gradient_tolerance = 1e-12;    //!< [-] converged when |∇V| ≤ this · scale
  double duplicate_angle = 1e-5;        //!< [rad] converged points this close are one equilibrium
  double singular_tolerance = 1e-9;     //!< [-] Hessian singular when |λ_min| ≤ this · scale
};

/// All relative equilibria of p (see make_potential for what is supported; throws EquilibriaError).
EquilibriumSet find_equilibria(const attsim::SimulatorParams<double>& p, const FinderOptions& options = {});

/// All critical points of V.
EquilibriumSet find_equilibria(const OrbitalPotential& V, const FinderOptions& options = {});

}  // namespace attsim::equilibria
