// reference_model.hpp — the reference equations of motion: nine direction cosines + Euler, in Real.
//
// An independent formulation of docs/model.md §2 (the firmware integrates a quaternion): the state is the
// matrix a = C_OB row by row (row i = orbital axis i in body axes) and the absolute rate omega_BN_B,
//   ȧ_i = a_i × ω_rel,   ω_rel = ω − ω0 Ŷ_B          (Poisson: vectors fixed in O, paper 1 eqs. 1.3–1.4)
//   A ṗ = M_x − (C − B) q r,  B q̇ = M_y − (A − C) r p,  C ṙ = M_z − (B − A) p q      (Euler)
// with the torques of reference_torques.hpp and the dipole field B_O of docs/model.md §4 at the time t.
// The rate is integrated scaled by rate_scale (so that every state component is of order one and one
// tolerance fits all). Hysteresis rods add one state each, the flux density over its saturation B/B_s
// (reference_dissipation.hpp), driven by the field's rate in body axes, which is formed here from the
// Poisson derivatives of the rows themselves: Ḃ_B,j = Σ_i (ȧ_ij B_O,i + a_ij Ḃ_O,i). Eddy currents use
// the same Ḃ_B. Parameters come from SimulatorParams<double> as plain numbers; no firmware function
// is called.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "attsim/field/igrf_field.hpp"
#include "attsim/sim/simulator_params.hpp"
#include "reference/reference_dissipation.hpp"
#include "reference/reference_igrf.hpp"
#include "reference/reference_torques.hpp"

namespace attsim::host::reference {

/// The rotation matrix (v_O = a v_B) of the quaternion (w, x, y, z) = q_OB, Hamilton, scalar first,
/// v_O = q ⊗ v_B ⊗ q*; q is normalised here in Real, so any non-zero q will do.
template <typename Real> Mat<Real> rotation_of_quaternion(Real w0, Real x0, Real y0, Real z0) {
  const Real n = std::sqrt(w0 * w0 + x0 * x0 + y0 * y0 + z0 * z0);
  const Real w = w0 / n, x = x0 / n, y = y0 / n, z = z0 / n;
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

/// Most hysteresis rods a model holds.
inline constexpr std::size_t max_rods = 8;

/// Integrated state: a_ij row-major in [0, 9), omega_BN_B / rate_scale in [9, 12), rod k's B/B_s at
/// 12 + k (unused entries stay zero).
template <typename Real> using State = std::array<Real, 12 + max_rods>;

template <typename Real> struct ReferenceModel {
  Vec<Real> J{};               //!< [kg m^2] A, B, C
  Real omega0 = 0;             //!< [rad/s] orbital rate sqrt(μ/R³)
  Real u0 = 0;                 //!< [rad] argument of latitude at t = 0
  Real field_scale = 0;        //!< [T] B_e (R_ref / R)³
  Real sin_i = 0, cos_i = 1;   //!< [-] of the inclination
  bool gravity_gradient = false;  //!< torques on/off
  bool magnet = false;
  bool shell = false;
  bool aero = false;
  Vec<Real> m{};               //!< [A m^2] permanent dipole, body axes
  Mat<Real> K{};               //!< [A m^2/T] susceptibility tensor, body axes
  Real Q = 0;                  //!< [N] drag force
  Vec<Real> r_cp{};            //!< [m] centre of pressure, body axes
  Real rate_scale = 1;         //!< [rad/s] unit of the integrated rate components
  Vec<Real> m_command{};       //!< [A m^2] commanded dipole, body axes (held over a segment)
  Vec<Real> tau_command{};     //!< [N m] commanded external torque, body axes
  std::array<ReferenceRod<Real>, max_rods> rods{};  //!< hysteresis rods [0, n_rods)
  std::size_t n_rods = 0;      //!< rods in use
  bool eddy = false;           //!< eddy-current damping on/off
  Mat<Real> M_eddy{};          //!< [S m^4] eddy-current tensor, body axes
  bool igrf = false;           //!< the field is IGRF-14 (geo), not the aligned dipole
  ReferenceIgrf<Real> geo;     //!< the reference's own IGRF on this orbit (reference_igrf.hpp)

  /// Switches the field to IGRF-14 of f (degree, epoch, RAAN, ERA at t = 0) on p's orbit.
  void set_igrf(const SimulatorParams<double>& p, const IgrfFieldParams<double>& f) {
    igrf = true;
    const int degree = f.max_degree > 0 && f.max_degree < 13 ? f.max_degree : 13;
    geo = ReferenceIgrf<Real>(degree, Real(f.epoch), Real(p.orbit.radius), Real(p.orbit.inclination), Real(f.raan),
                              Real(f.era_at_epoch));
  }

  /// The model of simulator parameters p (units as in SimulatorParams: SI, radians).
  static ReferenceModel from_params(const SimulatorParams<double>& p) {
    ReferenceModel r;
    for (std::size_t i = 0; i < 3; ++i) {
      const Eigen::Index e = static_cast<Eigen::Index>(i);
      r.J[i] = Real(p.inertia(e));
      r.m[i] = Real(p.magnet.m_B(e));
      r.r_cp[i] = Real(p.aero.r_cp_B(e));
      for (std::size_t j = 0; j < 3; ++j) r.K[i][j] = Real(p.shell.K(e, static_cast<Eigen::Index>(j)));
    }
    const Real R = Real(p.orbit.radius);
    r.omega0 = std::sqrt(Real(p.orbit.mu) / (R * R * R));
    r.u0 = Real(p.orbit.arg_latitude0);
    const Real ratio = Real(p.field.reference_radius) / R;
    r.field_scale = Real(p.field.equatorial) * ratio * ratio * ratio;
    r.sin_i = std::sin(Real(p.orbit.inclination));
    r.cos_i = std::cos(Real(p.orbit.inclination));
    r.gravity_gradient = p.gravity_gradient.enabled;
    r.magnet = p.magnet.enabled;
    r.shell = p.shell.enabled;
    r.aero = p.aero.enabled;
    r.Q = Real(p.aero.force);
    const Real w = std::sqrt(Real(p.omega_BN_B(0)) * Real(p.omega_BN_B(0)) + Real(p.omega_BN_B(1)) * Real(p.omega_BN_B(1)) +
                             Real(p.omega_BN_B(2)) * Real(p.omega_BN_B(2)));
    r.rate_scale = w > r.omega0 ? w : r.omega0;
    return r;
  }

  /// The initial state of p: a from q_OB (normalised here, in Real), the rate scaled.
  State<Real> initial_state(const SimulatorParams<double>& p) const {
    const Mat<Real> a = rotation_of_quaternion<Real>(Real(p.q_OB(0)), Real(p.q_OB(1)), Real(p.q_OB(2)), Real(p.q_OB(3)));
    State<Real> s{};
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) s[3 * i + j] = a[i][j];
    for (std::size_t i = 0; i < 3; ++i) s[9 + i] = Real(p.omega_BN_B(static_cast<Eigen::Index>(i))) / rate_scale;
    return s;
  }

  /// Sets the rods' initial flux: B0[k] [T] where given (has_B0[k]), else the limb of the sign of Ḣ at
  /// t = 0 through the initial H (ascending when Ḣ >= 0).
  void set_initial_flux(State<Real>& s, const std::array<Real, max_rods>& B0,
                        const std::array<bool, max_rods>& has_B0) const {
    Vec<Real> B_B{}, B_dot_B{};
    field_in_body(s, Real(0), B_B, B_dot_B);
    for (std::size_t k = 0; k < n_rods; ++k) {
      const ReferenceRod<Real>& r = rods[k];
      const Real B = has_B0[k] ? B0[k] : r.limb(r.along(B_B), !(r.along(B_dot_B) < 0));
      s[12 + k] = B / r.Bs;
    }
  }

  /// Adds a rod (up to max_rods); false when full.
  bool add_rod(const ReferenceRod<Real>& r) {
    if (n_rods >= max_rods) return false;
    rods[n_rods++] = r;
    return true;
  }

  /// Rod k's flux density [T] in state s.
  Real rod_flux(const State<Real>& s, std::size_t k) const { return s[12 + k] * rods[k].Bs; }

  static Dcm<Real> dcm(const State<Real>& s) {
    return {{{s[0], s[1], s[2]}, {s[3], s[4], s[5]}, {s[6], s[7], s[8]}}};
  }

  Vec<Real> rate(const State<Real>& s) const { return {s[9] * rate_scale, s[10] * rate_scale, s[11] * rate_scale}; }

  /// Whether a field-dependent torque is on.
  bool magnetic() const { return magnet || shell || dissipative() || commanded_dipole(); }

  /// Whether a model that dissipates energy (rods, eddy currents) is on.
  bool dissipative() const { return n_rods > 0 || eddy; }

  /// Whether a nonzero dipole or torque is commanded.
  bool commanded_dipole() const { return m_command[0] != 0 || m_command[1] != 0 || m_command[2] != 0; }
  bool commanded_torque() const { return tau_command[0] != 0 || tau_command[1] != 0 || tau_command[2] != 0; }

  /// Ḃ_O [T/s] at time t, the rate of the orbital components of the field.
  Vec<Real> field_rate_orbital(Real t) const {
    if (igrf) return geo.orbital_rate(u0, omega0, t);
    const Real u = u0 + omega0 * t;
    const Real k = field_scale * sin_i * omega0;
    return {-k * std::sin(u), Real(0), Real(-2) * k * std::cos(u)};
  }

  /// B_B [T] and Ḃ_B [T/s] at state s and time t, Ḃ_B from the Poisson derivatives of the rows of a.
  void field_in_body(const State<Real>& s, Real t, Vec<Real>& B_B, Vec<Real>& B_dot_B) const {
    const Dcm<Real> a = dcm(s);
    const Vec<Real> w = rate(s);
    const Vec<Real> wr = {w[0] - omega0 * a[1][0], w[1] - omega0 * a[1][1], w[2] - omega0 * a[1][2]};
    const Vec<Real> B_O = field_orbital(t), Bd_O = field_rate_orbital(t);
    B_B = to_body<Real>(a, B_O);
    B_dot_B = to_body<Real>(a, Bd_O);
    for (std::size_t i = 0; i < 3; ++i) {
      const Vec<Real> a_dot = {a[i][1] * wr[2] - a[i][2] * wr[1], a[i][2] * wr[0] - a[i][0] * wr[2],
                               a[i][0] * wr[1] - a[i][1] * wr[0]};
      for (std::size_t j = 0; j < 3; ++j) B_dot_B[j] += a_dot[j] * B_O[i];
    }
  }

  /// B_O [T] at time t: B_e (R_ref/R)³ (sin i cos u, cos i, −2 sin i sin u), u = u0 + ω0 t.
  Vec<Real> field_orbital(Real t) const {
    if (igrf) return geo.orbital(u0 + omega0 * t, t);
    const Real u = u0 + omega0 * t;
    return {field_scale * sin_i * std::cos(u), field_scale * cos_i, Real(-2) * field_scale * sin_i * std::sin(u)};
  }

  /// Sum of the enabled torques [N m] at attitude a and time t.
  Vec<Real> torque(const Dcm<Real>& a, Real t) const {
    Vec<Real> M{};
    auto add = [&M](const Vec<Real>& v) {
      for (std::size_t i = 0; i < 3; ++i) M[i] += v[i];
    };
    if (gravity_gradient) add(gravity_gradient_torque<Real>(a, J, omega0));
    if (aero) add(aerodynamic_torque<Real>(a, Q, r_cp));
    if (magnet || shell || commanded_dipole()) {
      const Vec<Real> B = to_body<Real>(a, field_orbital(t));
      if (magnet) add(dipole_torque<Real>(m, B));
      if (shell) add(induced_torque<Real>(K, B));
      if (commanded_dipole()) add(dipole_torque<Real>(m_command, B));
    }
    add(tau_command);
    return M;
  }

  /// ds/dt at (s, t): Poisson equations for the rows of a, Euler's equations for the rate.
  void operator()(const State<Real>& s, State<Real>& ds, Real t) const {
    const Dcm<Real> a = dcm(s);
    const Vec<Real> w = rate(s);
    const Vec<Real> wr = {w[0] - omega0 * a[1][0], w[1] - omega0 * a[1][1], w[2] - omega0 * a[1][2]};
    for (std::size_t i = 0; i < 3; ++i) {
      ds[3 * i + 0] = a[i][1] * wr[2] - a[i][2] * wr[1];
      ds[3 * i + 1] = a[i][2] * wr[0] - a[i][0] * wr[2];
      ds[3 * i + 2] = a[i][0] * wr[1] - a[i][1] * wr[0];
    }
    Vec<Real> M = torque(a, t);
    if (dissipative()) {
      Vec<Real> B_B{}, B_dot_B{};
      field_in_body(s, t, B_B, B_dot_B);
      for (std::size_t k = 0; k < n_rods; ++k) {
        const ReferenceRod<Real>& r = rods[k];
        const Real B = rod_flux(s, k);
        const Vec<Real> tk = r.torque(B, B_B);
        for (std::size_t i = 0; i < 3; ++i) M[i] += tk[i];
        ds[12 + k] = r.flux_rate(B, r.along(B_B), r.along(B_dot_B)) / r.Bs;
      }
      if (eddy) {
        const Vec<Real> te = eddy_current_torque<Real>(M_eddy, B_B, B_dot_B);
        for (std::size_t i = 0; i < 3; ++i) M[i] += te[i];
      }
    }
    for (std::size_t k = n_rods; k < max_rods; ++k) ds[12 + k] = 0;
    ds[9] = (M[0] - (J[2] - J[1]) * w[1] * w[2]) / (J[0] * rate_scale);
    ds[10] = (M[1] - (J[0] - J[2]) * w[2] * w[0]) / (J[1] * rate_scale);
    ds[11] = (M[2] - (J[1] - J[0]) * w[0] * w[1]) / (J[2] * rate_scale);
  }

  /// True when E below is a first integral: no command, no dissipation, and no field torque or a field
  /// constant in O (sin i = 0).
  bool jacobi_defined() const {
    if (commanded_dipole() || commanded_torque()) return false;  // the commands are inputs
    return !dissipative() && (!magnetic() || (!igrf && std::fabs(sin_i) < Real(1e-15)));
  }

  /// The Jacobi integral E [J] of docs/model.md §5 (only the enabled torques' potentials; rods and eddy
  /// currents have none, so with them this is the conservative part's value).
  Real jacobi(const State<Real>& s, Real t) const {
    const Dcm<Real> a = dcm(s);
    const Vec<Real> w = rate(s);
    Real E = 0;
    for (std::size_t j = 0; j < 3; ++j) {
      const Real wr = w[j] - omega0 * a[1][j];
      E += Real(0.5) * J[j] * wr * wr - Real(0.5) * omega0 * omega0 * J[j] * a[1][j] * a[1][j];
      if (gravity_gradient) E += Real(1.5) * omega0 * omega0 * J[j] * a[2][j] * a[2][j];
      if (aero) E += Q * r_cp[j] * a[0][j];
    }
    if (magnet || shell) {
      const Vec<Real> B = to_body<Real>(a, field_orbital(t));
      for (std::size_t i = 0; i < 3; ++i) {
        if (magnet) E -= m[i] * B[i];
        if (shell)
          for (std::size_t j = 0; j < 3; ++j) E -= Real(0.5) * B[i] * K[i][j] * B[j];
      }
    }
    return E;
  }
};

/// Largest |(a aᵀ − I)_ij|: how far the integrated direction cosines are from orthonormal.
template <typename Real> Real orthonormality_error(const Dcm<Real>& a) {
  Real worst = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      const Real d = a[i][0] * a[j][0] + a[i][1] * a[j][1] + a[i][2] * a[j][2] - (i == j ? Real(1) : Real(0));
      worst = std::fabs(d) > worst ? std::fabs(d) : worst;
    }
  return worst;
}

}  // namespace attsim::host::reference
