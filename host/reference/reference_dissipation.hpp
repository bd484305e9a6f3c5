// reference_dissipation.hpp — hysteresis rods and eddy-current damping, the reference's own formulas.
//
// Written from the physics of docs/model.md (hysteresis rods, eddy-current damping) (Flatley–Henretty rods in their ODE form, eddy currents in a
// conducting body), not from firmware/, which the reference must not call. Body axes; SI units.
//
// Rod (unit axis ê, volume V, coercivity H_c, remanence B_r, saturation B_s), with p = tan(π B_r/(2 B_s))/H_c:
//   H = ê·B_B/μ0, Ḣ = ê·Ḃ_B/μ0, limbs B±(H) = (2 B_s/π) atan(p (H ∓ H_c)) (+: ascending, Ḣ > 0).
// The flux is integrated as the angle θ = π B/(2 B_s) ∈ (−π/2, π/2) of the limb through it; with s = sgn Ḣ,
//   dB/dt = (2 p B_s/π) · [((H + s H_c) cos θ − sin θ / p) / (2 H_c)]² · Ḣ,
// which is the documented cos²θ ((H − H_opp)/(2 H_c))² form (docs/model.md) with cos θ taken into the bracket: no tan θ,
// so it stays finite and smooth in θ up to saturation, where it vanishes (|B| < B_s is kept by the ODE).
// The bracket is 1 on the active limb and 0 on the other one (just after a reversal of Ḣ).
// Moment m = (B V/μ0) ê, torque m × B_B.
//
// Eddy currents: τ = B_B × (M Ḃ_B), M symmetric positive semi-definite [S m⁴].
#pragma once

#include <cmath>

#include "reference/reference_torques.hpp"

namespace attsim::host::reference {

/// μ0 [T m/A]: the CODATA 2018 value, as the firmware's (4π·10⁻⁷ · (1 + 5.5·10⁻¹⁰)).
template <typename Real> constexpr Real mu0() { return Real(1.25663706212e-6L); }

/// One rod, in the reference's own units.
template <typename Real> struct ReferenceRod {
  Vec<Real> axis{};   //!< [-] unit axis ê, body axes
  Real volume = 0;    //!< [m^3] V
  Real Hc = 1;        //!< [A/m] coercivity
  Real Br = 0;        //!< [T] remanence
  Real Bs = 1;        //!< [T] saturation
  Real p = 0;         //!< [m/A] tan(π B_r / (2 B_s)) / H_c

  /// The rod with these parameters (axis normalised here).
  static ReferenceRod make(const Vec<Real>& e, Real V, Real Hc, Real Br, Real Bs) {
    ReferenceRod r;
    const Real n = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    r.axis = {e[0] / n, e[1] / n, e[2] / n};
    r.volume = V;
    r.Hc = Hc;
    r.Br = Br;
    r.Bs = Bs;
    const Real half_pi = Real(1.57079632679489661923132169163975144L);
    r.p = std::tan(half_pi * Br / Bs) / Hc;
    return r;
  }

  /// H along the axis [A/m] of a body-axis field (or field rate) v [T] (or [T/s]).
  Real along(const Vec<Real>& v) const { return (axis[0] * v[0] + axis[1] * v[1] + axis[2] * v[2]) / mu0<Real>(); }

  /// The limb B(H) [T]: ascending (H_dot >= 0) or descending.
  Real limb(Real H, bool ascending) const {
    const Real two_over_pi = Real(0.636619772367581343075535053490057448L);
    return two_over_pi * Bs * std::atan(p * (ascending ? H - Hc : H + Hc));
  }

  /// dB/dt [T/s] at flux B [T], field H [A/m] and its rate H_dot [A/(m s)].
  Real flux_rate(Real B, Real H, Real H_dot) const {
    const Real half_pi = Real(1.57079632679489661923132169163975144L);
    const Real theta = half_pi * B / Bs;
    const Real s = H_dot < 0 ? Real(-1) : Real(1);
    const Real bracket = ((H + s * Hc) * std::cos(theta) - std::sin(theta) / p) / (2 * Hc);
    return (p * Bs / half_pi) * bracket * bracket * H_dot;
  }

  /// Torque [N m] of the rod at flux B [T] in the body field B_B [T].
  Vec<Real> torque(Real B, const Vec<Real>& B_B) const {
    const Real k = B * volume / mu0<Real>();
    return dipole_torque<Real>({k * axis[0], k * axis[1], k * axis[2]}, B_B);
  }
};

/// Eddy-current torque B_B × (M Ḃ_B) [N m].
template <typename Real> Vec<Real> eddy_current_torque(const Mat<Real>& M, const Vec<Real>& B_B, const Vec<Real>& B_dot_B) {
  Vec<Real> v{};
  for (std::size_t i = 0; i < 3; ++i) v[i] = M[i][0] * B_dot_B[0] + M[i][1] * B_dot_B[1] + M[i][2] * B_dot_B[2];
  return {B_B[1] * v[2] - B_B[2] * v[1], B_B[2] * v[0] - B_B[0] * v[2], B_B[0] * v[1] - B_B[1] * v[0]};
}

}  // namespace attsim::host::reference
