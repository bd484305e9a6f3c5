// scenario_loader.cpp — strict TOML scenario reader (see scenario_loader.hpp and README.md here).
//
// Reading goes table by table: unknown keys are reported first (so a misspelt key is named as such,
// not as a missing one), then each key is read with its type, length and finiteness checked, then the
// assembled parameters go through the firmware's attsim::validate, whose Status is mapped back to the
// key that caused it. Internally a failure is a ScenarioError thrown to the API boundary, where it is
// turned into a LoadResult; nothing escapes the two public functions.
#include "scenario/scenario_loader.hpp"

#include <cmath>
#include <initializer_list>
#include <map>
#include <new>
#include <sstream>
#include <string_view>
#include <type_traits>
#include <utility>

#include <toml++/toml.h>

#include "attsim/core/constants.hpp"
#include "attsim/core/finite.hpp"
#include "attsim/math/angles.hpp"
#include "attsim/math/quaternion.hpp"
#include "attsim/sim/passive_magnetic_models.hpp"
#include "attsim/sim/simulator.hpp"
#include "attsim/sim/param_list.h"
#include "scenario/params_cast.hpp"
#include "scenario/run_limits.hpp"
#include "scenario/scenario_table.hpp"
#include "scenario/text_file.hpp"
#include "number_text.hpp"
#include "status_message.hpp"
#include "utc_epoch.hpp"

namespace attsim::host {
namespace {

/// Largest |ΔH|/H_c one step may make at the initial state of a scenario with rods: the rods' ODE is
/// stiff near a limb (attraction rate ≈ |Ḣ|/H_c), and RK4 follows it only while a step moves H by a
/// small part of H_c (docs/model.md, choosing the step).
constexpr double kMaxRodStepRatio = 0.25;

/// Relative slack when checking that a ratio of times is a whole number.
constexpr double kWholeSlack = 1e-9;

/// A load failure on its way to the API boundary.
struct ScenarioError {
  std::string message;  //!< full one-line message
  std::string key;      //!< dotted key, "" when none applies
};

const char* type_name(toml::node_type t) {
  switch (t) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    default: return "nothing";
  }
}

/// Builds messages with positions, and remembers where each key was read for later messages.
class Context {
 public:
  explicit Context(std::string source) : source_(std::move(source)) {}

  /// "<source>:<line>:<column>" of a node, or "<source>" when it has no position.
  std::string where(const toml::source_region& r) const {
    std::ostringstream s;
    s << source_;
    if (r.begin) s << ':' << r.begin.line << ':' << r.begin.column;
    return s.str();
  }

  [[noreturn]] void fail_at(const toml::source_region& r, const std::string& key, const std::string& what) const {
    throw ScenarioError{where(r) + ": key '" + key + "': " + what, key};
  }

  /// Fails at the position where `key` was read (or without a position if it was never read).
  [[noreturn]] void fail_key(const std::string& key, const std::string& what) const {
    const auto it = seen_.find(key);
    fail_at(it != seen_.end() ? it->second : toml::source_region{}, key, what);
  }

  /// Fails naming `key` at the position remembered for `position_key`, a name of one instance of it
  /// (rod_position_key), or where `key` was last read.
  [[noreturn]] void fail_key_at(const std::string& position_key, const std::string& key, const std::string& what) const {
    const auto it = seen_.find(position_key);
    if (it == seen_.end()) fail_key(key, what);
    fail_at(it->second, key, what);
  }

  void remember(const std::string& key, const toml::source_region& r) { seen_[key] = r; }
  bool was_read(const std::string& key) const { return seen_.count(key) != 0; }

 private:
  std::string source_;
  std::map<std::string, toml::source_region> seen_;  //!< key → position of its value
};

/// One TOML table being read: unknown keys rejected on entry, typed getters afterwards.
class TableReader {
 public:
  TableReader(Context& ctx, const toml::table& t, std::string path, std::initializer_list<const char*> allowed)
      : ctx_(ctx), t_(t), path_(std::move(path)) {
    for (auto&& [k, v] : t_) {
      bool known = false;
      for (const char* a : allowed) known = known || k.str() == a;
      if (!known) {
        const toml::source_region r = k.source().begin ? k.source() : v.source();
        ctx_.fail_at(r, dotted(k.str()), "unknown key (allowed here: " + join(allowed) + ")");
      }
    }
  }

  /// path.k; an empty key (TOML allows `"" = 1`) is written as "" so that the message still names one.
  std::string dotted(std::string_view k) const {
    const std::string key = k.empty() ? std::string("\"\"") : std::string(k);
    return path_.empty() ? key : path_ + "." + key;
  }

  bool has(const char* k) const { return t_.contains(k); }

  /// The node of key k, or nullptr when absent.
  const toml::node* find(const char* k) {
    const toml::node* n = t_.get(k);
    if (n) ctx_.remember(dotted(k), n->source());
    return n;
  }

  const toml::node& require(const char* k) {
    const toml::node* n = find(k);
    if (!n) ctx_.fail_at(t_.source(), dotted(k), "missing (required in [" + path_ + "])");
    return *n;
  }

  /// Exactly one of keys a and b must be present; returns true for a.
  bool one_of(const char* a, const char* b) {
    const bool ha = has(a), hb = has(b);
    if (ha && hb) {
      ctx_.fail_at(t_.get(b)->source(), dotted(b), std::string("conflicts with '") + dotted(a) + "': give only one");
    }
    if (!ha && !hb) {
      ctx_.fail_at(t_.source(), dotted(a), std::string("missing: give '") + a + "' or '" + b + "' in [" + path_ + "]");
    }
    return ha;
  }

  double number(const char* k) { return to_number(require(k), dotted(k)); }

  double number_or(const char* k, double fallback) {
    const toml::node* n = find(k);
    return n ? to_number(*n, dotted(k)) : fallback;
  }

  bool boolean(const char* k) { return to_bool(require(k), dotted(k)); }

  bool boolean_or(const char* k, bool fallback) {
    const toml::node* n = find(k);
    return n ? to_bool(*n, dotted(k)) : fallback;
  }

  std::string string_or(const char* k, const std::string& fallback) {
    const toml::node* n = find(k);
    if (!n) return fallback;
    if (!n->is_string()) ctx_.fail_at(n->source(), dotted(k), std::string("expected a string, got ") + type_name(n->type()));
    return n->as_string()->get();
  }

  template <std::size_t N> std::array<double, N> vector(const char* k) {
    return to_vector<N>(require(k), dotted(k));
  }

  std::array<std::array<double, 3>, 3> matrix3(const char* k) {
    const toml::node& n = require(k);
    const std::string key = dotted(k);
    const toml::array* rows = n.as_array();
    if (!rows || rows->size() != 3) {
      ctx_.fail_at(n.source(), key, "expected an array of 3 rows of 3 numbers, got " + describe_array(n));
    }
    std::array<std::array<double, 3>, 3> m{};
    for (std::size_t i = 0; i < 3; ++i) m[i] = to_vector<3>((*rows)[i], key + "[" + std::to_string(i) + "]");
    return m;
  }

  /// A sub-table, or nullptr when absent; anything else under that key is a type error.
  const toml::table* subtable(const char* k) {
    const toml::node* n = find(k);
    if (!n) return nullptr;
    if (!n->is_table()) ctx_.fail_at(n->source(), dotted(k), std::string("expected a table, got ") + type_name(n->type()));
    return n->as_table();
  }

  const toml::table& required_subtable(const char* k) {
    const toml::table* s = subtable(k);
    if (!s) ctx_.fail_at(t_.source(), dotted(k), "missing table [" + dotted(k) + "]");
    return *s;
  }

  const std::string& path() const { return path_; }

 private:
  static std::string join(std::initializer_list<const char*> names) {
    std::string s;
    for (const char* n : names) s += (s.empty() ? "" : ", ") + std::string(n);
    return s;
  }

  static std::string describe_array(const toml::node& n) {
    if (const toml::array* a = n.as_array()) return std::to_string(a->size()) + " elements";
    return type_name(n.type());
  }

  double to_number(const toml::node& n, const std::string& key) {
    double x = 0.0;
    if (const auto* i = n.as_integer()) {
      x = static_cast<double>(i->get());
    } else if (const auto* f = n.as_floating_point()) {
      x = f->get();
    } else {
      ctx_.fail_at(n.source(), key, std::string("expected a number, got ") + type_name(n.type()));
    }
    if (!std::isfinite(x)) ctx_.fail_at(n.source(), key, "must be finite, got " + number_text(x));
    return x;
  }

  bool to_bool(const toml::node& n, const std::string& key) {
    if (!n.is_boolean()) ctx_.fail_at(n.source(), key, std::string("expected true or false, got ") + type_name(n.type()));
    return n.as_boolean()->get();
  }

  template <std::size_t N> std::array<double, N> to_vector(const toml::node& n, const std::string& key) {
    const toml::array* a = n.as_array();
    if (!a || a->size() != N) {
      ctx_.fail_at(n.source(), key, "expected an array of " + std::to_string(N) + " numbers, got " + describe_array(n));
    }
    std::array<double, N> v{};
    for (std::size_t i = 0; i < N; ++i) {
      const toml::node& e = (*a)[i];
      if (!e.is_number()) {
        ctx_.fail_at(e.source(), key, "element " + std::to_string(i) + ": expected a number, got " + type_name(e.type()));
      }
      v[i] = e.is_integer() ? static_cast<double>(e.as_integer()->get()) : e.as_floating_point()->get();
      if (!std::isfinite(v[i])) {
        ctx_.fail_at(e.source(), key, "element " + std::to_string(i) + " must be finite, got " + number_text(v[i]));
      }
    }
    return v;
  }

  Context& ctx_;
  const toml::table& t_;
  std::string path_;
};

Vec3<double> vec3(const std::array<double, 3>& a) { return Vec3<double>(a[0], a[1], a[2]); }

/// The key a file used for the parameter whose key is `key` in attsim/sim/param_list.h (the first of
/// its alternative forms there); "run" for a parameter no file sets.
std::string key_as_written(std::string_view key, const ScenarioForm& f) {
  if (key.empty()) return "run";
  if (key == "orbit.radius") return f.orbit_by_altitude ? "orbit.altitude" : "orbit.radius";
  if (key == "initial.quaternion") return f.attitude == AttitudeForm::angles_deg ? "initial.angles_deg" : "initial.quaternion";
  if (key == "initial.rate_abs") return f.rate == RateForm::relative ? "initial.rate_rel" : "initial.rate_abs";
  if (key == "torques.shell.k") {
    switch (f.shell) {
      case ShellForm::k_axis: break;
      case ShellForm::permeability_volume_axis: return "torques.shell.volume";
      case ShellForm::susceptibility: return "torques.shell.susceptibility";
    }
  }
  return std::string(key);
}

/// The key most likely responsible for a non-finite derived parameter: the first non-finite member in
/// the order of attsim/sim/param_list.h, then the field's scale B_e (R_ref/R)³.
std::string locate_non_finite(const SimulatorParams<double>& p, const ScenarioForm& f) {
  const auto finite = [](const auto& m) {
    using M = std::decay_t<decltype(m)>;
    if constexpr (std::is_same_v<M, bool>) {
      return true;
    } else if constexpr (std::is_floating_point_v<M>) {
      return is_finite(m);
    } else {
      return all_finite(m);
    }
  };
#define ATTSIM_LOCATE_FIELD(type, name, dim, via, member, key, doc) \
  if (!finite(p.member)) return key_as_written(key, f);
  ATTSIM_PARAM_LIST(ATTSIM_LOCATE_FIELD, double)
#undef ATTSIM_LOCATE_FIELD
  if (!is_finite(DipoleField<double>(p.field, p.orbit.radius, p.orbit.inclination).magnitude_scale()))
    return "field.reference_radius";
  return "run";
}

/// The key a firmware validation Status refers to.
std::string key_of(Status s, const SimulatorParams<double>& p, const ScenarioForm& f) {
  switch (s) {
    case Status::non_finite_parameter: return locate_non_finite(p, f);
    case Status::non_positive_inertia:
    case Status::inertia_triangle_violated: return "satellite.inertia";
    case Status::invalid_time_step: return "run.step";
    case Status::orbit_below_surface: return f.orbit_by_altitude ? "orbit.altitude" : "orbit.radius";
    case Status::non_positive_gravity_constant: return "orbit.mu";
    case Status::non_positive_field_radius: return "field.reference_radius";
    case Status::invalid_initial_quaternion: return "initial.quaternion";
    case Status::zero_shell_axis: return "torques.shell.axis";
    case Status::asymmetric_susceptibility: return "torques.shell.susceptibility";
    case Status::negative_drag_force: return "torques.aero.force";
    default: return "scenario";
  }
}

void read_satellite(Context& ctx, TableReader& root, Scenario& sc) {
  TableReader t(ctx, root.required_subtable("satellite"), "satellite", {"inertia"});
  sc.params.inertia = vec3(t.vector<3>("inertia"));
}

void read_orbit(Context& ctx, TableReader& root, Scenario& sc) {
  TableReader t(ctx, root.required_subtable("orbit"), "orbit",
                {"altitude", "radius", "inclination_deg", "arg_latitude_deg", "mu", "raan_deg"});
  SimulatorParams<double>& p = sc.params;
  sc.form.orbit_by_altitude = t.one_of("altitude", "radius");
  if (sc.form.orbit_by_altitude) {
    sc.form.orbit_value = t.number("altitude");
    p.orbit.radius = Constants<double>::earth_radius + sc.form.orbit_value;
  } else {
    sc.form.orbit_value = t.number("radius");
    p.orbit.radius = sc.form.orbit_value;
  }
  const double deg = Constants<double>::pi / 180.0;
  sc.form.inclination_deg = t.number("inclination_deg");
  sc.form.arg_latitude_deg = t.number("arg_latitude_deg");
  p.orbit.inclination = sc.form.inclination_deg * deg;
  p.orbit.arg_latitude0 = sc.form.arg_latitude_deg * deg;
  p.orbit.mu = t.number_or("mu", Constants<double>::earth_mu);
  sc.field.raan_given = t.has("raan_deg");
  sc.field.raan_deg = t.number_or("raan_deg", 0.0);
  sc.field.igrf.raan = sc.field.raan_deg * deg;
}

void read_field(Context& ctx, TableReader& root, Scenario& sc) {
  const toml::table* f = root.subtable("field");
  if (!f) return;  // IGRF-2020 dipole defaults
  TableReader t(ctx, *f, "field", {"equatorial_T", "reference_radius", "model", "degree"});
  sc.params.field.equatorial = t.number_or("equatorial_T", Constants<double>::dipole_equatorial_field);
  sc.params.field.reference_radius = t.number_or("reference_radius", Constants<double>::dipole_reference_radius);
  const std::string model = t.string_or("model", "dipole");
  if (model == "dipole") {
    sc.field.model = FieldModel::dipole;
  } else if (model == "igrf") {
    sc.field.model = FieldModel::igrf;
  } else {
    ctx.fail_key("field.model", "expected \"dipole\" or \"igrf\", got \"" + model + "\"");
  }
  if (t.has("degree")) {
    const double n = t.number("degree");
    if (!sc.field.is_igrf()) ctx.fail_key("field.degree", "only with model = \"igrf\" (the dipole has no degree)");
    if (!(n >= 1.0 && n <= kMaxIgrfDegree && n == std::floor(n)))
      ctx.fail_key("field.degree", "expected a whole number 1 to 13, got " + number_text(n));
    sc.field.degree = static_cast<int>(n);
    sc.field.degree_given = true;
  }
  sc.field.igrf.max_degree = sc.field.degree;
}

void read_shell(Context& ctx, const toml::table& s, Scenario& sc) {
  TableReader t(ctx, s, "torques.shell", {"enabled", "k", "relative_permeability", "volume", "axis", "susceptibility"});
  SimulatorParams<double>& p = sc.params;
  // Exactly one of the three forms; the first key of a second form is the one reported.
  const bool has_k = t.has("k"), has_mu = t.has("relative_permeability") || t.has("volume"),
             has_K = t.has("susceptibility");
  if (!has_k && !has_mu && !has_K) {
    ctx.fail_at(s.source(), "torques.shell.k",
                "missing: give 'k' + 'axis', or 'relative_permeability' + 'volume' + 'axis', or 'susceptibility'");
  }
  if (int(has_k) + int(has_mu) + int(has_K) > 1) {
    const char* extra = has_K ? "susceptibility" : (t.has("relative_permeability") ? "relative_permeability" : "volume");
    ctx.fail_at(s.get(extra)->source(), t.dotted(extra),
                "conflicts with another form of [torques.shell]: give 'k', or 'relative_permeability' + 'volume', "
                "or 'susceptibility'");
  }
  const bool enabled = t.boolean_or("enabled", true);
  if (has_K) {
    sc.form.shell = ShellForm::susceptibility;
    if (t.has("axis")) {
      const toml::node* n = t.find("axis");
      ctx.fail_at(n->source(), "torques.shell.axis", "not used with 'susceptibility' (the tensor holds the axes)");
    }
    const auto K = t.matrix3("susceptibility");
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) p.shell.K(i, j) = K[std::size_t(i)][std::size_t(j)];
    p.shell.enabled = enabled;
    return;
  }
  double k = 0.0;
  if (has_k) {
    sc.form.shell = ShellForm::k_axis;
    k = sc.form.shell_k = t.number("k");
  } else {
    sc.form.shell = ShellForm::permeability_volume_axis;
    sc.form.shell_relative_permeability = t.number("relative_permeability");
    sc.form.shell_volume = t.number("volume");
    if (sc.form.shell_volume < 0.0) ctx.fail_key("torques.shell.volume", "must be >= 0 [m^3], got " + number_text(sc.form.shell_volume));
    k = (sc.form.shell_relative_permeability - 1.0) * sc.form.shell_volume / Constants<double>::vacuum_permeability;
  }
  sc.form.shell_axis = t.vector<3>("axis");
  const Status st = make_shell<double>(k, vec3(sc.form.shell_axis), p.shell);
  if (st != Status::ok) {
    ctx.fail_key(st == Status::zero_shell_axis ? "torques.shell.axis" : (has_k ? "torques.shell.k" : "torques.shell.volume"),
                 std::string(status_message(st)) + " (" + status_name(st) + ")");
  }
  p.shell.enabled = enabled;
}

/// The key of rod field a Status of HysteresisRod::validate refers to.
const char* rod_key_of(Status s, const HysteresisRod<double>& r) {
  switch (s) {
    case Status::zero_rod_axis: return "torques.hysteresis_rod.axis";
    case Status::non_positive_rod_volume: return "torques.hysteresis_rod.volume";
    case Status::non_positive_rod_coercivity: return "torques.hysteresis_rod.coercivity";
    case Status::non_positive_rod_saturation: return "torques.hysteresis_rod.saturation";
    case Status::invalid_rod_remanence: return "torques.hysteresis_rod.remanence";
    case Status::rod_flux_density_out_of_range: return "torques.hysteresis_rod.initial_flux_density";
    default: return r.volume > 0 && r.coercivity > 0 ? "torques.hysteresis_rod.saturation" : "torques.hysteresis_rod.volume";
  }
}

/// The name under which the position of rod i's `key` (its leaf) is remembered: every rod's table has the
/// same keys, so `torques.hysteresis_rod.volume` alone would point at the last rod.
std::string rod_position_key(int i, const std::string& key) {
  return "torques.hysteresis_rod[" + std::to_string(i) + "]." + key.substr(key.rfind('.') + 1);
}

/// [[torques.hysteresis_rod]]: an array of tables, one per rod.
void read_rods(Context& ctx, TableReader& t, Scenario& sc) {
  HysteresisRods<double, kMaxRods>& rods = sc.passive.rods;
  rods.enabled = false;
  rods.count = 0;
  const toml::node* n = t.find("hysteresis_rod");
  if (!n) return;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables()) {
    ctx.fail_at(n->source(), "torques.hysteresis_rod",
                std::string("expected an array of tables ([[torques.hysteresis_rod]], one per rod), got ") + type_name(n->type()));
  }
  if (a->size() > static_cast<std::size_t>(kMaxRods)) {
    ctx.fail_at((*a)[kMaxRods].source(), "torques.hysteresis_rod",
                std::to_string(a->size()) + " rods, more than the capacity " + std::to_string(kMaxRods) + " (" +
                    status_name(Status::too_many_rods) + ")");
  }
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table& rt = *(*a)[i].as_table();
    TableReader r(ctx, rt, "torques.hysteresis_rod",
                  {"axis", "volume", "coercivity", "remanence", "saturation", "initial_flux_density"});
    for (auto&& [k, v] : rt) ctx.remember(rod_position_key(static_cast<int>(i), std::string(k.str())), v.source());
    HysteresisRod<double>& rod = rods.rods[i];
    rod.axis_B = vec3(r.vector<3>("axis"));
    rod.volume = r.number("volume");
    rod.coercivity = r.number("coercivity");
    rod.remanence = r.number("remanence");
    rod.saturation = r.number("saturation");
    rod.has_initial_flux_density = r.has("initial_flux_density");
    rod.initial_flux_density = r.number_or("initial_flux_density", 0.0);
    const Status st = rod.validate();
    if (st != Status::ok) {
      const std::string key = rod_key_of(st, rod);
      ctx.fail_key_at(rod_position_key(static_cast<int>(i), key), key,
                      "rod " + std::to_string(i + 1) + ": " + status_message(st) + " (" + status_name(st) + ")");
    }
  }
  rods.count = static_cast<int>(a->size());
  rods.enabled = rods.count > 0;
}

/// [torques.eddy_current]: `coefficient` (M = m I) or `tensor` (3×3, symmetric positive semi-definite).
void read_eddy(Context& ctx, TableReader& t, Scenario& sc) {
  EddyCurrentDamping<double>& e = sc.passive.eddy;
  e.enabled = false;
  sc.form.eddy_present = false;
  const toml::table* et = t.subtable("eddy_current");
  if (!et) return;
  TableReader r(ctx, *et, "torques.eddy_current", {"enabled", "coefficient", "tensor"});
  sc.form.eddy_present = true;
  const bool scalar = r.one_of("coefficient", "tensor");
  const std::string key = scalar ? "torques.eddy_current.coefficient" : "torques.eddy_current.tensor";
  if (scalar) {
    sc.form.eddy = EddyForm::coefficient;
    sc.form.eddy_coefficient = r.number("coefficient");
    if (sc.form.eddy_coefficient < 0.0) {
      ctx.fail_key(key, "must be >= 0 [S m^4], got " + number_text(sc.form.eddy_coefficient) + " (" +
                            status_name(Status::indefinite_eddy_tensor) + ")");
    }
    e.set_isotropic(sc.form.eddy_coefficient);
  } else {
    sc.form.eddy = EddyForm::tensor;
    const auto M = r.matrix3("tensor");
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) e.M(i, j) = M[std::size_t(i)][std::size_t(j)];
  }
  const Status st = e.validate();
  if (st != Status::ok) ctx.fail_key(key, std::string(status_message(st)) + " (" + status_name(st) + ")");
  e.enabled = r.boolean_or("enabled", true);
}

void read_torques(Context& ctx, TableReader& root, Scenario& sc) {
  TableReader t(ctx, root.required_subtable("torques"), "torques",
                {"gravity_gradient", "magnet", "shell", "aero", "hysteresis_rod", "eddy_current"});
  SimulatorParams<double>& p = sc.params;
  p.gravity_gradient.enabled = t.boolean("gravity_gradient");
  p.magnet.enabled = false;
  if (const toml::table* m = t.subtable("magnet")) {
    TableReader mt(ctx, *m, "torques.magnet", {"enabled", "dipole"});
    p.magnet.enabled = mt.boolean_or("enabled", true);
    p.magnet.m_B = vec3(mt.vector<3>("dipole"));
  }
  p.shell.enabled = false;
  if (const toml::table* s = t.subtable("shell")) read_shell(ctx, *s, sc);
  p.aero.enabled = false;
  if (const toml::table* a = t.subtable("aero")) {
    TableReader at(ctx, *a, "torques.aero", {"enabled", "force", "center_of_pressure"});
    p.aero.enabled = at.boolean_or("enabled", true);
    p.aero.force = at.number("force");
    p.aero.r_cp_B = vec3(at.vector<3>("center_of_pressure"));
  }
  read_rods(ctx, t, sc);
  read_eddy(ctx, t, sc);
}

/// Reads [initial] (after [orbit], whose rate turns rate_rel into omega_BN_B).
void read_initial(Context& ctx, TableReader& root, Scenario& sc) {
  TableReader t(ctx, root.required_subtable("initial"), "initial", {"angles_deg", "quaternion", "rate_rel", "rate_abs"});
  SimulatorParams<double>& p = sc.params;
  const bool by_angles = t.one_of("angles_deg", "quaternion");
  Mat3<double> C_OB = Mat3<double>::Identity();
  bool have_attitude = true;
  if (by_angles) {
    sc.form.attitude = AttitudeForm::angles_deg;
    sc.form.angles_deg = t.vector<3>("angles_deg");
    const double deg = Constants<double>::pi / 180.0;
    C_OB = dcm_from_angles<double>(Vec3<double>(sc.form.angles_deg[0] * deg, sc.form.angles_deg[1] * deg,
                                                sc.form.angles_deg[2] * deg));
    p.q_OB = quaternion_from_dcm<double>(C_OB);
  } else {
    sc.form.attitude = AttitudeForm::quaternion;
    const std::array<double, 4> q = t.vector<4>("quaternion");
    p.q_OB = Vec4<double>(q[0], q[1], q[2], q[3]);
    // A zero quaternion is left for validation to name; any other is normalised as the firmware does.
    const double scale = p.q_OB.cwiseAbs().maxCoeff();
    have_attitude = scale > 0.0;
    if (have_attitude) C_OB = dcm_from_quaternion<double>(Vec4<double>(p.q_OB / scale));
  }
  const bool relative = t.one_of("rate_rel", "rate_abs");
  sc.form.rate = relative ? RateForm::relative : RateForm::absolute;
  sc.form.rate_value = t.vector<3>(relative ? "rate_rel" : "rate_abs");
  p.omega_BN_B = vec3(sc.form.rate_value);
  // omega_BN_B = omega_BO_B + ω0 Ŷ_B (Ŷ_B the second row of C_OB); the orbit has been read already.
  // With an unusable attitude or orbit the rate is left as written, for validation to name the cause.
  if (relative && have_attitude && p.orbit.validate() == Status::ok) {
    p.omega_BN_B = vec3(sc.form.rate_value) + p.orbit.rate() * Vec3<double>(C_OB.row(1).transpose());
  }
}

void read_run(Context& ctx, TableReader& root, Scenario& sc) {
  const toml::table& run = root.required_subtable("run");
  TableReader t(ctx, run, "run", {"step", "duration", "output_every", "scalar", "epoch"});
  if (!t.has("epoch")) ctx.remember("run.epoch", run.source());  // a missing epoch is reported at [run]
  sc.params.dt = t.number("step");
  sc.run.duration = t.number("duration");
  sc.run.output_every = t.number("output_every");
  const std::string scalar = t.string_or("scalar", "double");
  if (scalar == "double") {
    sc.run.scalar = Scalar::float64;
  } else if (scalar == "float") {
    sc.run.scalar = Scalar::float32;
  } else {
    ctx.fail_key("run.scalar", "expected \"double\" or \"float\", got \"" + scalar + "\"");
  }
  if (t.has("epoch")) {
    sc.field.epoch = t.string_or("epoch", "");
    UtcEpoch e;
    std::string why;
    if (!parse_utc_epoch(sc.field.epoch, e, why)) ctx.fail_key("run.epoch", why);
    // t = 0 is the epoch: the coefficients' decimal year and the Earth rotation angle there (UT1 ≈ UTC).
    sc.field.igrf.epoch = e.decimal_year();
    const double days = e.days_since_j2000(), whole = std::floor(days);
    sc.field.igrf.era_at_epoch =
        static_cast<double>(earth_rotation_angle<long double>(static_cast<long>(whole), static_cast<long double>(days - whole)));
  }
}

/// The IGRF field's own requirements: an epoch, inside the model's years.
void check_field(const Context& ctx, const Scenario& sc) {
  if (!sc.field.is_igrf()) return;
  if (sc.field.epoch.empty())
    ctx.fail_key("run.epoch", "missing: [field] model = \"igrf\" needs the epoch of t = 0 "
                                                    "(ISO 8601 UTC, e.g. \"2026-03-20T12:00:00Z\")");
  const Status st = sc.field.igrf.validate();
  if (st != Status::ok) {
    ctx.fail_key("run.epoch", "decimal year " + number_text(sc.field.igrf.epoch) + ": " + status_message(st) + " (" +
                                  status_name(st) + ")");
  }
}

/// [settle] (optional): what `attsim settle` calls settled.
void read_settle(Context& ctx, TableReader& root, Scenario& sc) {
  const toml::table* st = root.subtable("settle");
  if (!st) return;
  TableReader t(ctx, *st, "settle", {"body_axis", "target", "threshold_deg", "window"});
  SettleSettings& s = sc.settle;
  s.present = true;
  if (t.has("body_axis")) {
    s.has_body_axis = true;
    s.body_axis = t.vector<3>("body_axis");
    if (s.body_axis[0] == 0.0 && s.body_axis[1] == 0.0 && s.body_axis[2] == 0.0)
      ctx.fail_key("settle.body_axis", "must not be the zero vector");
  }
  if (const toml::node* n = t.find("target")) {
    if (n->is_string()) {
      if (n->as_string()->get() != "field")
        ctx.fail_at(n->source(), "settle.target", "expected \"field\" or [x, y, z] in orbital axes, got \"" +
                                                      n->as_string()->get() + "\"");
      s.target_is_field = true;
    } else {
      s.target_is_field = false;
      s.target_O = t.vector<3>("target");
      if (s.target_O[0] == 0.0 && s.target_O[1] == 0.0 && s.target_O[2] == 0.0)
        ctx.fail_key("settle.target", "must not be the zero vector");
    }
  }
  s.threshold_deg = t.number_or("threshold_deg", 10.0);
  if (!(s.threshold_deg > 0.0 && s.threshold_deg <= 180.0))
    ctx.fail_key("settle.threshold_deg", "must be in (0, 180] [deg], got " + number_text(s.threshold_deg));
  if (t.has("window")) {
    s.has_window = true;
    s.window_s = t.number("window");
    if (!(s.window_s >= 0.0)) ctx.fail_key("settle.window", "must be >= 0 [s], got " + number_text(s.window_s));
  }
}

/// Fails naming run.step when one step would move a rod's H by more than kMaxRodStepRatio H_c at the
/// initial state (the firmware's own measure, HysteresisRods::max_step_ratio).
void check_rod_step(const Context& ctx, const Scenario& sc) {
  if (!(sc.passive.rods.enabled && sc.passive.rods.count > 0)) return;
  Simulator<double, PassiveMagneticModels<double, kMaxRods>> sim;
  if (sim.init(sc.params, sc.passive.rods, sc.passive.eddy) != Status::ok) return;  // named elsewhere
  const auto& sys = sim.dynamics();
  const auto c = sys.context(sim.state(), sim.time());
  const double ratio = sim.models().template get<HysteresisRods<double, kMaxRods>>().max_step_ratio(c, sc.params.dt);
  if (ratio > kMaxRodStepRatio) {
    const double dt_max = sc.params.dt * kMaxRodStepRatio / ratio;
    ctx.fail_key("run.step", "cannot resolve the hysteresis rods at the initial rates: one step moves H by " +
                                 number_text(ratio) + " H_c (at most " + number_text(kMaxRodStepRatio) +
                                 "); use a step of at most " + number_text(dt_max) + " s");
  }
}

/// Whole-number ratio a / b (b > 0) of at most max_run_steps(scalar), or fails naming key.
std::uint64_t whole_ratio(const Context& ctx, double a, double b, Scalar scalar, const std::string& key,
                          const std::string& what) {
  const double r = a / b;
  if (!(r <= static_cast<double>(max_run_steps(scalar)))) {
    ctx.fail_key(key, what + " gives " + number_text(r) + " steps, more than a " + scalar_name(scalar) +
                          " run can take: " + run_limit_reason(scalar) + "; shorten run.duration or lengthen run.step");
  }
  const double n = std::round(r);
  if (!(n >= 1.0) || std::fabs(r - n) > kWholeSlack * n) {
    ctx.fail_key(key, what + " is not a whole positive multiple (ratio " + number_text(r) + ")");
  }
  return static_cast<std::uint64_t>(n);
}

void check_run(const Context& ctx, const Scenario& sc) {
  const double step = sc.params.dt;
  if (!(sc.run.duration > 0.0)) ctx.fail_key("run.duration", "must be > 0 [s], got " + number_text(sc.run.duration));
  if (!(sc.run.output_every > 0.0)) {
    ctx.fail_key("run.output_every", "must be > 0 [s], got " + number_text(sc.run.output_every));
  }
  whole_ratio(ctx, sc.run.output_every, step, sc.run.scalar, "run.output_every", "output_every / step");
  whole_ratio(ctx, sc.run.duration, step, sc.run.scalar, "run.duration", "duration / step");
  whole_ratio(ctx, sc.run.duration, sc.run.output_every, sc.run.scalar, "run.duration", "duration / output_every");
}

/// The rods and the eddy tensor as a float run takes them: each number rounded to float (a volume finite in
/// double can overflow there), then the firmware's checks.
void validate_passive_in_float(const Context& ctx, const Scenario& sc) {
  // Fails naming key at the position remembered as `at`.
  const auto fail = [&](const std::string& at, const std::string& key, Status st, const std::string& what) {
    ctx.fail_key_at(at, key, what + status_message(st) + " once rounded to float (" + status_name(st) + ")");
  };
  const HysteresisRods<float, kMaxRods> rods = rods_cast<float>(sc.passive.rods);
  if (rods.enabled) {
    for (int i = 0; i < rods.count; ++i) {
      const HysteresisRod<float>& r = rods.rods[i];
      const Status st = r.validate();
      if (st == Status::ok) continue;
      const bool moment = st == Status::non_finite_parameter &&
                          !std::isfinite(r.volume / Constants<float>::vacuum_permeability);
      const std::string key = moment ? "torques.hysteresis_rod.volume" : rod_key_of(st, sc.passive.rods.rods[i]);
      fail(rod_position_key(i, key), key, st, "rod " + std::to_string(i + 1) + ": ");
    }
    const Status st = rods.validate();  // the rods together (their total volume)
    const std::string key = "torques.hysteresis_rod.volume";
    if (st != Status::ok) fail(key, key, st, "the rods together: ");
  }
  const EddyCurrentDamping<float> eddy = eddy_cast<float>(sc.passive.eddy);
  if (eddy.enabled) {
    const Status st = eddy.validate();
    const bool scalar = sc.form.eddy == EddyForm::coefficient;
    const std::string key = scalar ? "torques.eddy_current.coefficient" : "torques.eddy_current.tensor";
    if (st != Status::ok) fail(key, key, st, "");
  }
}

void validate_with_firmware(const Context& ctx, const Scenario& sc) {
  const Status s = validate(sc.params);
  if (s != Status::ok) {
    ctx.fail_key(key_of(s, sc.params, sc.form), std::string(status_message(s)) + " (" + status_name(s) + ")");
  }
  if (sc.run.scalar == Scalar::float32) {
    const SimulatorParams<float> pf = params_cast<float>(sc.params);
    const Status sf = validate(pf);
    if (sf != Status::ok) {
      ctx.fail_key(key_of(sf, params_cast<double>(pf), sc.form),
                   std::string(status_message(sf)) + " once rounded to float (" + status_name(sf) + ")");
    }
    validate_passive_in_float(ctx, sc);
  }
}

Scenario read_root(Context& ctx, const toml::table& root_table, std::string_view source) {
  Scenario sc;
  sc.source = std::string(source);
  sc.params = SimulatorParams<double>{};
  TableReader root(ctx, root_table, "", {"satellite", "orbit", "field", "torques", "initial", "run", "settle"});
  read_satellite(ctx, root, sc);
  read_orbit(ctx, root, sc);
  read_field(ctx, root, sc);
  read_torques(ctx, root, sc);
  read_initial(ctx, root, sc);
  read_run(ctx, root, sc);
  read_settle(ctx, root, sc);
  validate_with_firmware(ctx, sc);
  check_field(ctx, sc);
  check_run(ctx, sc);
  check_rod_step(ctx, sc);
  return sc;
}

/// s with control characters written as \xNN, so that a message stays one line whatever the file held
/// (toml++ quotes the offending text, and a quoted TOML key may contain any character).
std::string one_line(const std::string& s) {
  static const char hex[] = "0123456789abcdef";
  std::string out;
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f) {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 0xf];
    } else {
      out += ch;
    }
  }
  return out;
}

LoadResult failure(const std::string& message, const std::string& key) {
  LoadResult r;
  r.error = one_line(message);
  r.key = one_line(key);
  return r;
}

}  // namespace

LoadResult parse_scenario(std::string_view text, std::string_view source_name) noexcept {
  try {
    const std::string source(source_name.empty() ? std::string_view("<scenario>") : source_name);
    Context ctx(source);
    toml::table root;
    try {
      root = toml::parse(text, source);
    } catch (const toml::parse_error& e) {
      return failure(ctx.where(e.source()) + ": TOML syntax error: " + std::string(e.description()), "");
    }
    LoadResult r;
    r.scenario = read_root(ctx, root, source);
    return r;
  } catch (const ScenarioError& e) {
    return failure(e.message, e.key);
  } catch (const std::bad_alloc&) {
    return failure(std::string(source_name) + ": out of memory while reading the scenario", "");
  } catch (const std::exception& e) {
    return failure(std::string(source_name) + ": " + e.what(), "");
  } catch (...) {
    return failure(std::string(source_name) + ": unexpected error while reading the scenario", "");
  }
}

LoadResult load_scenario_table(const toml::table& root, std::string_view source_name) noexcept {
  try {
    const std::string source(source_name.empty() ? std::string_view("<scenario>") : source_name);
    Context ctx(source);
    LoadResult r;
    r.scenario = read_root(ctx, root, source);
    return r;
  } catch (const ScenarioError& e) {
    return failure(e.message, e.key);
  } catch (...) {
    return failure(std::string(source_name) + ": unexpected error while reading the scenario", "");
  }
}

LoadResult load_scenario_file(const std::string& path) noexcept {
  const TextFile f = read_text_file(path, "scenario");
  if (!f.ok) return failure(f.error, "");
  return parse_scenario(f.text, path);
}

}  // namespace attsim::host
