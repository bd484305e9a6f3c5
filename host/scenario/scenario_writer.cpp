// scenario_writer.cpp — TOML text of a scenario (see scenario_writer.hpp).
#include "scenario/scenario_writer.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "attsim/core/constants.hpp"

namespace attsim::host {
namespace {

/// "key = value" padded so that comments line up, then "# comment" (if any).
std::string line(const std::string& key, const std::string& value, const std::string& comment = "") {
  std::string s = key + " = " + value;
  if (!comment.empty()) {
    if (s.size() < 40) s.resize(40, ' ');
    s += " # " + comment;
  }
  return s + "\n";
}

/// Shortest text that reads back to exactly x, always with a '.' or an exponent (a TOML float).
std::string num(double x) {
  char buf[400];
  const double a = std::fabs(x);
  const bool fixed = a == 0.0 || (a >= 1e-4 && a < 1e7);
  const std::to_chars_result r = fixed ? std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed)
                                       : std::to_chars(buf, buf + sizeof buf, x, std::chars_format::scientific);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

/// "[a, b, c]" of the first n entries of v (an Eigen vector or row).
template <typename V> std::string vec(const V& v, Eigen::Index n) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < n; ++i) s += (i ? ", " : "") + num(static_cast<double>(v(i)));
  return s + "]";
}

template <std::size_t N> std::string vec(const std::array<double, N>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < N; ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

std::string vec3(const Vec3<double>& v) { return vec(v, 3); }

}  // namespace

std::string scenario_to_toml(const Scenario& sc) {
  const SimulatorParams<double>& p = sc.params;
  const ScenarioForm& f = sc.form;
  std::ostringstream o;
  o << "# attsim scenario (contract 1, docs/contracts.md). SI units; angles in degrees where the key says _deg.\n";
  o << "# Every key is required unless marked optional; unknown keys are errors.\n\n";
  o << "[satellite]\n";
  o << line("inertia", vec3(p.inertia), "kg m^2: principal moments A, B, C about body x, y, z");
  o << "\n[orbit]\n";
  if (f.orbit_by_altitude) {
    o << line("altitude", num(f.orbit_value), "m above 6378137 m (or radius = ..., m)");
  } else {
    o << line("radius", num(f.orbit_value), "m (or altitude = ..., m above 6378137 m)");
  }
  o << line("inclination_deg", num(f.inclination_deg), "deg");
  o << line("arg_latitude_deg", num(f.arg_latitude_deg), "deg, u at t = 0");
  o << line("mu", num(p.orbit.mu), "m^3/s^2 (optional)");
  const GeoField& g = sc.field;
  if (g.raan_given || g.is_igrf()) o << line("raan_deg", num(g.raan_deg), "deg, right ascension of the node (optional, 0)");
  o << "\n[field]                                  # centred aligned dipole (optional table and keys)\n";
  o << line("equatorial_T", num(p.field.equatorial), "T, B_e");
  o << line("reference_radius", num(p.field.reference_radius), "m, R_ref");
  if (g.is_igrf()) {
    o << line("model", "\"igrf\"", "\"dipole\" (the aligned dipole above) or \"igrf\" (IGRF-14; needs run.epoch)");
    if (g.degree_given) o << line("degree", std::to_string(g.degree), "1 to 13 (optional, 13)");
  }
  o << "\n[torques]\n";
  o << line("gravity_gradient", p.gravity_gradient.enabled ? "true" : "false");
  o << "# A torque table that is absent is off; `enabled = false` (optional) in one switches it off too.\n";
  o << "[torques.magnet]                         # permanent dipole\n";
  if (!p.magnet.enabled) o << line("enabled", "false");
  o << line("dipole", vec3(p.magnet.m_B), "A m^2, body axes");
  // An absent shell table (off, with the zero axis of an unset form) is left out: a zero axis does not
  // load back, and a table the loader accepted always has a non-zero one.
  const bool shell_absent = !p.shell.enabled && f.shell == ShellForm::k_axis &&
                            f.shell_axis[0] == 0.0 && f.shell_axis[1] == 0.0 && f.shell_axis[2] == 0.0;
  if (!shell_absent) {
    o << "[torques.shell]                          # induced magnetization\n";
    if (!p.shell.enabled) o << line("enabled", "false");
    switch (f.shell) {
      case ShellForm::k_axis:
        o << line("k", num(f.shell_k), "A m^2 per T: m_ind = k (B.e) e");
        o << line("axis", vec(f.shell_axis), "body axes (normalised)");
        break;
      case ShellForm::permeability_volume_axis:
        o << line("relative_permeability", num(f.shell_relative_permeability), "-, mu_r");
        o << line("volume", num(f.shell_volume), "m^3; k = (mu_r - 1) V / mu0");
        o << line("axis", vec(f.shell_axis), "body axes (normalised)");
        break;
      case ShellForm::susceptibility:
        o << line("susceptibility",
                  "[" + vec(p.shell.K.row(0), 3) + ", " + vec(p.shell.K.row(1), 3) + ", " + vec(p.shell.K.row(2), 3) + "]",
                  "A m^2 per T, symmetric: m_ind = K B_B");
        break;
    }
  }
  o << "[torques.aero]                           # drag at a centre of pressure\n";
  if (!p.aero.enabled) o << line("enabled", "false");
  o << line("force", num(p.aero.force), "N, Q");
  o << line("center_of_pressure", vec3(p.aero.r_cp_B), "m, body axes");
  const PassiveMagnetics& pm = sc.passive;
  for (int i = 0; i < pm.rods.count; ++i) {
    const HysteresisRod<double>& r = pm.rods.rods[i];
    o << "[[torques.hysteresis_rod]]               # one table per rod (optional, at most " << kMaxRods << ")\n";
    o << line("axis", vec3(r.axis_B), "body axes (normalised)");
    o << line("volume", num(r.volume), "m^3, V");
    o << line("coercivity", num(r.coercivity), "A/m, H_c");
    o << line("remanence", num(r.remanence), "T, B_r < B_s");
    o << line("saturation", num(r.saturation), "T, B_s");
    if (r.has_initial_flux_density)
      o << line("initial_flux_density", num(r.initial_flux_density), "T, B(0) (optional: the limb of the initial sign of dH/dt)");
  }
  if (f.eddy_present) {
    o << "[torques.eddy_current]                   # tau = B_B x (M dB_B/dt)\n";
    if (!pm.eddy.enabled) o << line("enabled", "false");
    if (f.eddy == EddyForm::coefficient) {
      o << line("coefficient", num(f.eddy_coefficient), "S m^4, M = coefficient I (or tensor = 3x3)");
    } else {
      const Mat3<double>& M = pm.eddy.M;
      o << line("tensor", "[" + vec(M.row(0), 3) + ", " + vec(M.row(1), 3) + ", " + vec(M.row(2), 3) + "]",
                "S m^4, symmetric positive semi-definite");
    }
  }
  o << "\n[initial]\n";
  if (f.attitude == AttitudeForm::angles_deg) {
    o << line("angles_deg", vec(f.angles_deg), "pitch, yaw, roll (or quaternion = [w, x, y, z], q_OB)");
  } else {
    o << line("quaternion", vec(p.q_OB, 4), "q_OB = [w, x, y, z] (or angles_deg = [pitch, yaw, roll])");
  }
  if (f.rate == RateForm::relative) {
    o << line("rate_rel", vec(f.rate_value), "rad/s, omega_BO_B (or rate_abs = omega_BN_B)");
  } else {
    o << line("rate_abs", vec(f.rate_value), "rad/s, omega_BN_B (or rate_rel = omega_BO_B)");
  }
  o << "\n[run]\n";
  o << line("step", num(p.dt), "s");
  o << line("duration", num(sc.run.duration), "s, a whole number of output intervals");
  o << line("output_every", num(sc.run.output_every), "s, a whole number of steps");
  o << line("scalar", std::string("\"") + scalar_name(sc.run.scalar) + "\"", "\"double\" or \"float\" (optional, double)");
  if (!g.epoch.empty()) o << line("epoch", "\"" + g.epoch + "\"", "ISO 8601 UTC at t = 0 (required with [field] model = \"igrf\")");
  const SettleSettings& st = sc.settle;
  if (st.present) {
    o << "\n[settle]                                 # attsim settle (optional table and keys)\n";
    if (st.has_body_axis) o << line("body_axis", vec(st.body_axis), "body axes (default: the magnet's direction)");
    o << line("target", st.target_is_field ? std::string("\"field\"") : vec(st.target_O),
              "\"field\" or [x, y, z] in orbital axes");
    o << line("threshold_deg", num(st.threshold_deg), "deg");
    if (st.has_window) o << line("window", num(st.window_s), "s (default: one orbital period)");
  }
  return o.str();
}

}  // namespace attsim::host
