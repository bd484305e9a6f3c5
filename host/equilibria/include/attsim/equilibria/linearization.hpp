// attsim/equilibria/linearization.hpp — the linearised equations about a relative equilibrium.
//
// Variables: φ [rad], the body-axis rotation from the equilibrium attitude C0 (C_OB = C0 exp(φ^)), and
// ω_rel = omega_BO_B [rad/s]. To first order Euler's equations with ω = ω_rel + ω0 Ŷ_B give
//   φ̇ = ω_rel,    J ω̇_rel = −G ω_rel − H φ,
//   G ω = ω0 [ J (Ŷ × ω) + ω × (J Ŷ) + Ŷ × (J ω) ]       (gyroscopic, Gᵀ = −G), Ŷ = Ŷ_B at C0,
//   H = ∇²V at C0                                        (potential.hpp).
// Its spectrum is symmetric under λ → −λ and λ → λ̄ (a gyroscopic system), so an equilibrium is
// linearly stable exactly when every eigenvalue is on the imaginary axis.
#pragma once

#include <array>
#include <complex>

#include <Eigen/Core>

#include "attsim/equilibria/potential.hpp"

namespace attsim::equilibria {

/// Linear stability class of an equilibrium.
enum class LinearStability {
  stable,       //!< every eigenvalue on the imaginary axis (within the tolerance)
  unstable,     //!< an eigenvalue with a positive real part
  undetermined  //!< the Hessian is singular (a bifurcation point): the linearisation does not decide
};

/// "stable", "unstable" or "undetermined".
const char* to_string(LinearStability s);

using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// The 6×6 matrix A of d(φ, ω_rel)/dt = A (φ, ω_rel) about C0 with Hessian H.
Matrix6d linearised_matrix(const OrbitalPotential& V, const Eigen::Matrix3d& C0, const Eigen::Matrix3d& H);

/// Eigenvalues of any 6×6 real matrix [its units], by descending real part then imaginary part.
std::array<std::complex<double>, 6> sorted_eigenvalues(const Matrix6d& A);

struct LinearAnalysis {
  std::array<std::complex<double>, 6> eigenvalues;  //!< [1/s] of A, by descending real part then imaginary
  double max_real_part = 0.0;                        //!< [1/s] growth rate of the fastest-growing mode
  double spectral_radius = 0.0;                      //!< [1/s] largest |λ|
  LinearStability stability = LinearStability::undetermined;  //!< the verdict
};

/// Relative tolerance on Re λ: |Re λ| ≤ this · max|λ| counts as on the imaginary axis. Eigenvalue pairs of a
/// Hamiltonian spectrum that (nearly) coincide are computed with errors near √ε ≈ 1.5e-8 of the spectral radius.
inline constexpr double kImaginaryAxisTolerance = 1e-6;

/// Eigenvalues of A and the verdict; `hessian_singular` forces `undetermined`.
LinearAnalysis analyse_linearisation(const OrbitalPotential& V, const Eigen::Matrix3d& C0, const Eigen::Matrix3d& H,
                                     bool hessian_singular);

}  // namespace attsim::equilibria
