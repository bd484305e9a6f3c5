// attsim/equilibria/potential.hpp — the potential part of the Jacobi integral as a function on SO(3).
//
// At rest in the orbital frame (ω_rel = 0) the Jacobi integral E of docs/model.md §5 is its potential part
//   V(C_OB) = Σ_{i = X, Y, Z} [ l_i · u_i + ½ u_iᵀ S_i u_i ]                                   [J]
// with u_X = X̂_B, u_Y = Ŷ_B, u_Z = Ẑ_B the rows of C_OB (the orbital axes in body components) and
//   S_Z = 3 ω0² J                      gravity gradient, (3/2) ω0² Ẑ_Bᵀ J Ẑ_B
//   S_Y = −ω0² J − b² K                centrifugal term −½ ω0² Ŷ_Bᵀ J Ŷ_B; induced magnetization −½ B_Bᵀ K B_B
//   l_Y = −b m                         permanent dipole −m · B_B
//   l_X = Q r_cp                       drag at the centre of pressure, Q r_cp · X̂_B
// where B_O = b Ŷ is the field on an equatorial orbit (b = B_e (R_ref/R)³ cos i, i = 0 or 180°).
// Relative equilibria are the critical points of V (docs/model.md §6). Derivatives are taken with respect to
// a body-axis rotation φ [rad], C_OB → C_OB exp(φ^):
//   ∇V  = Σ_i G_i × u_i,  G_i = l_i + S_i u_i                 [N m]  (minus the torque in the rotating frame)
//   ∇²V = Σ_i [ ½(G_i u_iᵀ + u_i G_iᵀ) − (G_i · u_i) I + u_i^ᵀ S_i u_i^ ]    [J/rad²]
// Since |u_i| = 1, the isotropic part of each S_i only adds a constant: it is kept in `constant` and the
// S_i stored are trace-free, so that round-off in ∇V scales with what shapes V, not with J itself.
#pragma once

#include <array>

#include <Eigen/Core>

#include "attsim/sim/simulator_params.hpp"

namespace attsim::equilibria {

struct OrbitalPotential {
  std::array<Eigen::Vector3d, 3> l;  //!< [J] linear coefficients l_X, l_Y, l_Z (body axes)
  std::array<Eigen::Matrix3d, 3> S;  //!< [J] quadratic coefficients S_X, S_Y, S_Z (symmetric, trace-free)
  double constant = 0.0;             //!< [J] Σ_i ½ tr(S_i)/3, the isotropic parts removed from the S_i
  Eigen::Vector3d inertia;           //!< [kg m^2] principal moments (A, B, C), for the linearisation
  double omega0 = 0.0;               //!< [rad/s] orbital rate
  double scale = 0.0;                //!< [J] size of what shapes V: Σ|l_i| + Σ|S_i|_F

  /// V [J] at C_OB.
  double value(const Eigen::Matrix3d& C_OB) const;

  /// ∇V [N m] at C_OB: minus the total torque on the body at rest in the orbital frame.
  Eigen::Vector3d gradient(const Eigen::Matrix3d& C_OB) const;

  /// ∇V [N m] and ∇²V [J/rad²] at C_OB in one pass.
  void derivatives(const Eigen::Matrix3d& C_OB, Eigen::Vector3d& gradient, Eigen::Matrix3d& hessian) const;
};

/// The potential of a simulator parameter set: gravity gradient and drag on any circular orbit, the
/// magnetic torques on an equatorial one. Throws EquilibriaError when the parameters fail the firmware's
/// validation or when a magnetic torque is on with an inclined orbit (the field then turns in the
/// orbital frame and there is no relative equilibrium to find).
OrbitalPotential make_potential(const attsim::SimulatorParams<double>& p);

}  // namespace attsim::equilibria
