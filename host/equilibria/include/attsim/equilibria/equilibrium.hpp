// attsim/equilibria/equilibrium.hpp — what the finder reports: each relative equilibrium and the whole set.
//
// Conventions: C_OB as in docs/model.md §1 (v_O = C_OB v_B, rows X̂_B, Ŷ_B, Ẑ_B); angles (pitch α, yaw β, roll γ)
// of firmware/math/angles.hpp in radians; the Hessian is ∇²V of potential.hpp in body-axis rotations.
#pragma once

#include <array>
#include <complex>
#include <vector>

#include <Eigen/Core>

#include "attsim/equilibria/linearization.hpp"
#include "attsim/equilibria/potential.hpp"

namespace attsim::equilibria {

/// One isolated relative equilibrium (ω_rel = 0, zero total torque in the orbital frame).
struct Equilibrium {
  Eigen::Matrix3d C_OB = Eigen::Matrix3d::Identity();         //!< [-] attitude, v_O = C_OB v_B
  Eigen::Vector3d angles = Eigen::Vector3d::Zero();           //!< [rad] pitch α, yaw β, roll γ
  double potential = 0.0;                                     //!< [J] V, the Jacobi integral at rest
  double residual_torque = 0.0;                               //!< [N m] |∇V| at the reported attitude
  Eigen::Vector3d hessian_eigenvalues = Eigen::Vector3d::Zero();  //!< [J/rad^2] of ∇²V, ascending
  int morse_index = 0;                                        //!< [-] number of negative Hessian eigenvalues
  bool hessian_singular = false;                              //!< |smallest eigenvalue| below tolerance (bifurcation)
  bool energy_minimum = false;                                //!< ∇²V positive definite: sufficient for stability
  LinearAnalysis linear;                                      //!< eigenvalues of the linearisation and verdict
};

/// A non-isolated (degenerate) family of critical points, reported but not counted as equilibria.
struct DegenerateSet {
  Eigen::Matrix3d C_OB = Eigen::Matrix3d::Identity();  //!< [-] one attitude on the family
  int dimension = 0;                                    //!< [-] dimension of the family (1: a curve; 3: all of SO(3))
  int points_found = 0;                                 //!< [-] converged starts that landed on it
  bool closed_curve = false;                            //!< a one-dimensional family was traced round to its start
};

/// Everything found for one parameter set.
struct EquilibriumSet {
  OrbitalPotential potential;                 //!< the potential the equilibria are critical points of
  std::vector<Equilibrium> equilibria;        //!< isolated equilibria, by ascending potential
  std::vector<DegenerateSet> degenerate;      //!< non-isolated families (empty in the generic case)
  int starts = 0;                             //!< [-] Newton starts run in total
  int converged = 0;                          //!< [-] starts that converged to a critical point
  int morse_alternating_sum = 0;              //!< [-] Σ (−1)^index over non-singular equilibria
  bool morse_check_passed = false;            //!< that sum is 0 = χ(SO(3)), as it must be when none is missed
};

}  // namespace attsim::equilibria
