// attsim/torques/induced_magnetization.hpp — torque of a soft (permeable) body magnetized by the field.
//
// Linear, demagnetization neglected (docs/model.md §4): m_ind = K B_B with K a constant symmetric
// susceptibility tensor in body axes [A m^2 / T]; a shell (or rod) along unit axis ê is K = k ê êᵀ,
// k = (μ_r − 1) V / μ0.
//   M = (K B_B) × B_B          [N m]      (shell: k (B·ê)(ê × B))
//   potential: −½ B_Bᵀ K B_B   [J]
#pragma once

#include <cmath>

#include "attsim/core/finite.hpp"
#include "attsim/core/inline.hpp"
#include "attsim/core/status.hpp"
#include "attsim/dynamics/torque_context.hpp"
#include "attsim/math/mat3_times.hpp"

namespace attsim {

/// Magnetization induced in soft-magnetic material, m = K B_B (stateless, conservative).
template <typename T> struct InducedMagnetization {
  bool enabled = false;             //!< include this torque
  Mat3<T> K = Mat3<T>::Zero();      //!< [A m^2 / T] susceptibility tensor, body axes, symmetric

  /// (K B_B) × B_B [N m].
  ATTSIM_ALWAYS_INLINE Vec3<T> torque(const TorqueContext<T>& c) const noexcept {
    return mat3_times(K, c.B_B).cross(c.B_B);
  }

  /// −½ B_Bᵀ K B_B [J], its term of the Jacobi integral.
  T potential(const TorqueContext<T>& c) const noexcept { return T(-0.5) * c.B_B.dot(K * c.B_B); }

  static constexpr bool magnetic = true;  //!< depends on the field

  static constexpr bool conservative = true;  //!< derives from potential()

  /// non_finite_parameter, asymmetric_susceptibility (K not symmetric to 64 ε of its largest entry), or ok.
  Status validate() const noexcept {
    if (!all_finite(K)) return Status::non_finite_parameter;
    const T scale = K.cwiseAbs().maxCoeff();
    const T tol = T(64) * Eigen::NumTraits<T>::epsilon() * scale;
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j)
        if (std::fabs(K(i, j) - K(j, i)) > tol) return Status::asymmetric_susceptibility;
    return Status::ok;
  }
};

/// Sets `out` to the single-axis shell K = k ê êᵀ (ê = axis / |axis|), k [A m^2 / T]; enables it.
/// Returns zero_shell_axis for a zero axis and non_finite_parameter for NaN/inf; `out` is untouched then.
template <typename T>
inline Status make_shell(T k, const Vec3<T>& axis, InducedMagnetization<T>& out) noexcept {
  if (!is_finite(k) || !all_finite(axis)) return Status::non_finite_parameter;
  const T n = axis.norm();
  if (!(n > T(0)) || !is_finite(n)) return Status::zero_shell_axis;
  const Vec3<T> e = axis / n;
  out.K = k * (e * e.transpose());
  out.enabled = true;
  return Status::ok;
}

}  // namespace attsim
