// attsim/torques/eddy_current_damping.hpp — torque of the eddy currents the changing field drives in the
// body's conducting parts (docs/model.md, eddy-current damping).
//
//   τ = B_B × (M dB_B/dt)      [N m],  dB_B/dt = C_OBᵀ (dB_O/dt) − omega_BO_B × B_B
// M a symmetric positive semi-definite tensor [S m^4] in body axes (M = m I for an isotropic body; a thin
// conducting spherical shell of radius R, thickness d, conductivity σ: m = (2π/3) σ R⁴ d). In a field
// held fixed, dB_B/dt = −ω × B_B and τ = −m |B|² ω_⊥: the rate perpendicular to B decays with time
// constant I/(m |B|²), the parallel rate is untouched. Dissipative: no potential.
#pragma once

#include <cmath>

#include "attsim/core/finite.hpp"
#include "attsim/core/inline.hpp"
#include "attsim/core/status.hpp"
#include "attsim/dynamics/torque_context.hpp"
#include "attsim/math/mat3_times.hpp"

namespace attsim {

/// Eddy currents in conducting structure: τ = B_B × (M dB_B/dt) (stateless, dissipative).
template <typename T> struct EddyCurrentDamping {
  bool enabled = false;          //!< include this torque
  Mat3<T> M = Mat3<T>::Zero();   //!< [S m^4] damping tensor, body axes, symmetric positive semi-definite

  static constexpr bool magnetic = true;       //!< reads the field and its rate
  static constexpr bool needs_rates = true;    //!< reads dB_B/dt
  static constexpr bool conservative = false;  //!< dissipates kinetic energy

  /// B_B × (M dB_B/dt) [N m].
  ATTSIM_ALWAYS_INLINE Vec3<T> torque(const RateContext<T>& c) const noexcept {
    return c.B_B.cross(mat3_times(M, c.dB_B_dt));
  }

  /// Sets M = m I, m [S m^4] (enables nothing).
  void set_isotropic(T m) noexcept { M = m * Mat3<T>::Identity(); }

  /// non_finite_parameter, asymmetric_eddy_tensor, indefinite_eddy_tensor (a principal minor below the
  /// rounding slack), or ok.
  Status validate() const noexcept {
    detail::link_passive_status_names();  // this program reports the tensor's statuses by name
    if (!all_finite(M)) return Status::non_finite_parameter;
    const T scale = M.cwiseAbs().maxCoeff();
    const T tol = T(64) * Eigen::NumTraits<T>::epsilon() * scale;
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j)
        if (std::fabs(M(i, j) - M(j, i)) > tol) return Status::asymmetric_eddy_tensor;
    if (!(scale > T(0))) return Status::ok;  // M = 0: no damping
    // Positive semi-definite: every principal minor >= 0 (Sylvester's criterion for semi-definiteness
    // needs all seven, not only the leading ones), on M / max|M_ij| so that no product overflows, with a
    // few ulps of slack for a tensor that is semi-definite before rounding.
    const Mat3<T> N = M * (T(0.5) / scale) + M.transpose() * (T(0.5) / scale);
    const T e = T(64) * Eigen::NumTraits<T>::epsilon();
    const T a = N(0, 0), b = N(1, 1), d = N(2, 2), xy = N(0, 1), xz = N(0, 2), yz = N(1, 2);
    if (a < -e || b < -e || d < -e) return Status::indefinite_eddy_tensor;
    if (a * b - xy * xy < -e || a * d - xz * xz < -e || b * d - yz * yz < -e) return Status::indefinite_eddy_tensor;
    const T det = a * (b * d - yz * yz) - xy * (xy * d - yz * xz) + xz * (xy * yz - b * xz);
    if (det < -e) return Status::indefinite_eddy_tensor;
    return Status::ok;
  }
};

}  // namespace attsim
