// campaign_spec.cpp — see campaign_spec.hpp. A failure is a SpecError thrown to the API boundary.
#include "campaign/campaign_spec.hpp"

#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <sstream>

#include <toml++/toml.h>

#include "number_text.hpp"
#include "scenario/text_file.hpp"

namespace attsim::campaign {
namespace {

struct SpecError {
  std::string message;  //!< one line
  std::string key;      //!< dotted key
};

std::string where(const std::string& source, const toml::source_region& r) {
  std::ostringstream s;
  s << source;
  if (r.begin) s << ':' << r.begin.line << ':' << r.begin.column;
  return s.str();
}

using host::number_text;

/// One table of the campaign file: unknown keys refused on entry, typed getters afterwards.
class Table {
 public:
  Table(const std::string& source, const toml::table& t, std::string path, std::initializer_list<const char*> allowed)
      : source_(source), t_(t), path_(std::move(path)) {
    for (auto&& [k, v] : t_) {
      bool known = false;
      std::string list;
      for (const char* a : allowed) {
        known = known || k.str() == a;
        list += (list.empty() ? "" : ", ") + std::string(a);
      }
      if (!known) fail(k.source().begin ? k.source() : v.source(), key(k.str()), "unknown key (allowed here: " + list + ")");
    }
  }

  std::string key(std::string_view k) const {
    const std::string name(k.empty() ? std::string_view("\"\"") : k);
    return path_.empty() ? name : path_ + "." + name;
  }

  [[noreturn]] void fail(const toml::source_region& r, const std::string& k, const std::string& what) const {
    throw SpecError{where(source_, r) + ": key '" + k + "': " + what, k};
  }

  const toml::node* find(const char* k) const { return t_.get(k); }
  bool has(const char* k) const { return t_.contains(k); }

  const toml::node& require(const char* k) const {
    const toml::node* n = find(k);
    if (!n) fail(t_.source(), key(k), "missing (required in [" + path_ + "])");
    return *n;
  }

  double number(const char* k) const { return to_number(require(k), key(k)); }

  std::optional<double> number_opt(const char* k) const {
    const toml::node* n = find(k);
    return n ? std::optional<double>(to_number(*n, key(k))) : std::nullopt;
  }

  std::string string(const char* k) const {
    const toml::node& n = require(k);
    if (!n.is_string()) fail(n.source(), key(k), "expected a string");
    return n.as_string()->get();
  }

  std::uint64_t count(const char* k, std::int64_t min) const {
    const toml::node& n = require(k);
    if (!n.is_integer()) fail(n.source(), key(k), "expected a whole number");
    const std::int64_t v = n.as_integer()->get();
    if (v < min) fail(n.source(), key(k), "must be >= " + std::to_string(min) + ", got " + std::to_string(v));
    return static_cast<std::uint64_t>(v);
  }

  bool boolean_or(const char* k, bool fallback) const {
    const toml::node* n = find(k);
    if (!n) return fallback;
    if (!n->is_boolean()) fail(n->source(), key(k), "expected true or false");
    return n->as_boolean()->get();
  }

  std::array<double, 3> unit_vector(const toml::node& n, const std::string& k) const {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 3) fail(n.source(), k, "expected an array of 3 numbers");
    std::array<double, 3> v{};
    for (std::size_t i = 0; i < 3; ++i) v[i] = to_number((*a)[i], k);
    const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(norm > 0.0) || !std::isfinite(norm)) fail(n.source(), k, "must be a non-zero direction");
    for (double& x : v) x /= norm;
    return v;
  }

  /// Refuses key k (present) as not belonging to `what`.
  void refuse(const char* k, const std::string& what) const {
    if (const toml::node* n = find(k)) fail(n->source(), key(k), "not used with " + what);
  }

  const toml::table& table() const { return t_; }

 private:
  double to_number(const toml::node& n, const std::string& k) const {
    double x = 0.0;
    if (const auto* i = n.as_integer()) {
      x = static_cast<double>(i->get());
    } else if (const auto* f = n.as_floating_point()) {
      x = f->get();
    } else {
      fail(n.source(), k, "expected a number");
    }
    if (!std::isfinite(x)) fail(n.source(), k, "must be finite, got " + number_text(x));
    return x;
  }

  const std::string& source_;
  const toml::table& t_;
  std::string path_;
};

const toml::table& required_table(const std::string& source, const toml::table& root, const char* name) {
  const toml::node* n = root.get(name);
  if (!n) throw SpecError{where(source, root.source()) + ": key '" + name + "': missing table [" + name + "]", name};
  if (!n->is_table()) throw SpecError{where(source, n->source()) + ": key '" + name + "': expected a table", name};
  return *n->as_table();
}

std::optional<Metric> metric_of(const std::string& s) {
  for (Metric m : kAllMetrics)
    if (s == metric_name(m)) return m;
  return std::nullopt;
}

SettleSpec read_settle(const Table& t) {
  SettleSpec s;
  if (const toml::node* n = t.find("body_axis")) s.body_axis_B = t.unit_vector(*n, t.key("body_axis"));
  if (const toml::node* target = t.find("target")) {
    if (target->is_string()) {
      if (target->as_string()->get() != "field") {
        t.fail(target->source(), t.key("target"), "expected \"field\" or a direction [x, y, z] in the orbital frame");
      }
    } else {
      s.target_O = t.unit_vector(*target, t.key("target"));
    }
  }
  s.threshold_deg = t.number_opt("threshold_deg");
  if (s.threshold_deg && !(*s.threshold_deg > 0.0 && *s.threshold_deg <= 180.0)) {
    t.fail(t.find("threshold_deg")->source(), t.key("threshold_deg"), "must be in (0, 180] [deg], got " + number_text(*s.threshold_deg));
  }
  s.window_s = t.number_opt("window_s");
  if (s.window_s && !(*s.window_s >= 0.0)) {
    t.fail(t.find("window_s")->source(), t.key("window_s"), "must be >= 0 [s], got " + number_text(*s.window_s));
  }
  s.stop_when_settled = t.boolean_or("stop_when_settled", true);
  return s;
}

Dispersion read_dispersion(const std::string& source, const toml::node& n, std::size_t i) {
  const std::string name = "dispersion[" + std::to_string(i) + "]";
  if (!n.is_table()) throw SpecError{where(source, n.source()) + ": key '" + name + "': expected a table", name};
  const Table t(source, *n.as_table(), name, {"key", "distribution", "sigma", "mean", "low", "high", "cone_deg"});
  Dispersion d;
  d.name = name;
  d.key = t.string("key");
  d.where = where(source, t.require("key").source());
  if (d.key.empty()) t.fail(t.require("key").source(), t.key("key"), "must name a scenario key");
  const std::string dist = t.string("distribution");
  const toml::source_region dist_at = t.require("distribution").source();
  if (dist == "normal") {
    d.distribution = Distribution::normal;
    d.sigma = t.number("sigma");
    if (!(d.sigma > 0.0)) t.fail(t.require("sigma").source(), t.key("sigma"), "must be > 0, got " + number_text(d.sigma));
    d.mean = t.number_opt("mean");
    for (const char* k : {"low", "high", "cone_deg"}) t.refuse(k, "distribution 'normal' (give sigma, and mean optionally)");
  } else if (dist == "uniform") {
    d.distribution = Distribution::uniform;
    d.low = t.number("low");
    d.high = t.number("high");
    if (!(d.high > d.low)) t.fail(t.require("high").source(), t.key("high"), "must be > low (" + number_text(d.low) + "), got " + number_text(d.high));
    for (const char* k : {"sigma", "mean", "cone_deg"}) t.refuse(k, "distribution 'uniform' (give low and high)");
  } else if (dist == "uniform_rotation" || dist == "uniform_direction") {
    const bool rotation = dist == "uniform_rotation";
    d.distribution = rotation ? Distribution::uniform_rotation : Distribution::uniform_direction;
    if (const auto c = t.number_opt("cone_deg")) {
      d.cone_deg = *c;
      if (!(d.cone_deg > 0.0 && d.cone_deg <= 180.0)) t.fail(t.find("cone_deg")->source(), t.key("cone_deg"), "must be in (0, 180] [deg], got " + number_text(d.cone_deg));
    }
    for (const char* k : {"sigma", "mean", "low", "high"}) t.refuse(k, "distribution '" + dist + "' (give cone_deg optionally)");
    if (rotation && d.key != "initial.attitude") {
      t.fail(t.require("key").source(), t.key("key"), "distribution 'uniform_rotation' applies to 'initial.attitude', not '" + d.key + "'");
    }
  } else {
    t.fail(dist_at, t.key("distribution"), "expected normal, uniform, uniform_rotation or uniform_direction, got \"" + dist + "\"");
  }
  return d;
}

CampaignSpec read_root(const std::string& source, const toml::table& root) {
  const Table top(source, root, "", {"campaign", "settle", "dispersion"});
  (void)top;
  CampaignSpec spec;
  spec.path = source;
  const Table c(source, required_table(source, root, "campaign"), "campaign", {"scenario", "runs", "seed", "metrics"});
  const std::string scenario = c.string("scenario");
  if (scenario.empty()) c.fail(c.require("scenario").source(), "campaign.scenario", "must name the base scenario file");
  const std::filesystem::path base = std::filesystem::path(source).parent_path();
  spec.scenario_path = std::filesystem::path(scenario).is_absolute() ? scenario : (base / scenario).lexically_normal().string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(spec.scenario_path, ec)) {
    c.fail(c.require("scenario").source(), "campaign.scenario", "no base scenario file " + spec.scenario_path);
  }
  spec.runs = c.count("runs", 1);
  spec.seed = c.count("seed", 0);
  if (const toml::node* s = root.get("settle")) {
    if (!s->is_table()) throw SpecError{where(source, s->source()) + ": key 'settle': expected a table", "settle"};
    spec.settle = read_settle(Table(source, *s->as_table(), "settle",
                                    {"body_axis", "target", "threshold_deg", "window_s", "stop_when_settled"}));
  }
  std::vector<bool> wanted(kAllMetrics.size(), false);
  if (const toml::node* m = c.find("metrics")) {
    const toml::array* a = m->as_array();
    if (!a || a->empty()) c.fail(m->source(), "campaign.metrics", "expected a non-empty array of metric names");
    for (const toml::node& e : *a) {
      const std::optional<Metric> metric = e.is_string() ? metric_of(e.as_string()->get()) : std::nullopt;
      if (!metric) {
        std::string names;
        for (Metric x : kAllMetrics) names += (names.empty() ? "" : ", ") + std::string(metric_name(x));
        c.fail(e.source(), "campaign.metrics", "unknown metric (known: " + names + ")");
      }
      if (wanted[static_cast<std::size_t>(*metric)]) {
        c.fail(e.source(), "campaign.metrics", "'" + std::string(metric_name(*metric)) + "' is listed twice");
      }
      wanted[static_cast<std::size_t>(*metric)] = true;
    }
  } else {
    wanted.assign(kAllMetrics.size(), true);
  }
  for (Metric x : kAllMetrics)
    if (wanted[static_cast<std::size_t>(x)]) spec.metrics.push_back(x);
  if (const toml::node* d = root.get("dispersion")) {
    const toml::array* a = d->as_array();
    if (!a) throw SpecError{where(source, d->source()) + ": key 'dispersion': expected [[dispersion]] tables", "dispersion"};
    for (std::size_t i = 0; i < a->size(); ++i) {
      Dispersion disp = read_dispersion(source, (*a)[i], i);
      for (const Dispersion& other : spec.dispersions) {
        if (other.key == disp.key) {
          throw SpecError{disp.where + ": key '" + disp.name + ".key': '" + disp.key + "' is dispersed already by " + other.name,
                          disp.name + ".key"};
        }
      }
      spec.dispersions.push_back(std::move(disp));
    }
  }
  return spec;
}

CampaignLoad failure(std::string message, std::string key) {
  CampaignLoad r;
  for (char& ch : message)
    if (static_cast<unsigned char>(ch) < 0x20) ch = ' ';
  r.error = std::move(message);
  r.key = std::move(key);
  return r;
}

}  // namespace

const char* metric_name(Metric m) noexcept {
  switch (m) {
    case Metric::settled: return "settled";
    case Metric::settle_time_s: return "settle_time_s";
    case Metric::final_angle_deg: return "final_angle_deg";
    case Metric::final_rotation_to_field_deg: return "final_rotation_to_field_deg";
    case Metric::max_angle_deg: return "max_angle_deg";
    case Metric::max_rate_rad_s: return "max_rate_rad_s";
    case Metric::energy_drift: return "energy_drift";
  }
  return "?";
}

CampaignLoad parse_campaign(std::string_view text, const std::string& source) noexcept {
  try {
    toml::table root;
    try {
      root = toml::parse(text, source);
    } catch (const toml::parse_error& e) {
      return failure(where(source, e.source()) + ": TOML syntax error: " + std::string(e.description()), "");
    }
    CampaignLoad r;
    r.spec = read_root(source, root);
    return r;
  } catch (const SpecError& e) {
    return failure(e.message, e.key);
  } catch (...) {
    return failure(source + ": unexpected error while reading the campaign file", "");
  }
}

CampaignLoad load_campaign_file(const std::string& path) noexcept {
  const host::TextFile f = host::read_text_file(path, "campaign");
  if (!f.ok) return failure(f.error, "");
  return parse_campaign(f.text, path);
}

}  // namespace attsim::campaign
