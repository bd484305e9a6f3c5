// dispersion.cpp — see dispersion.hpp.
#include "campaign/dispersion.hpp"

#include <cmath>
#include <sstream>

#include "attsim/core/constants.hpp"
#include "attsim/math/quaternion.hpp"
#include "campaign/sampler.hpp"
#include "scenario/scenario_table.hpp"

namespace attsim::campaign {
namespace {

constexpr double kDeg = Constants<double>::pi / 180.0;

/// The node at path p under root, or nullptr; `why` says where the walk stopped.
const toml::node* find_node(const toml::table& root, const KeyPath& p, std::string& why) {
  const toml::node* n = &root;
  std::string walked;
  for (const KeyPath::Step& step : p.steps) {
    if (!step.key.empty()) {
      walked += (walked.empty() ? "" : ".") + step.key;
      const toml::table* t = n->as_table();
      if (!t) {
        why = "'" + walked + "' is under a value, not a table";
        return nullptr;
      }
      n = t->get(step.key);
      if (!n) {
        why = "'" + walked + "' is not in the base scenario (write it there to disperse it)";
        return nullptr;
      }
      continue;
    }
    const toml::array* a = n->as_array();
    if (!a) {
      why = "'" + walked + "' is not an array";
      return nullptr;
    }
    if (step.index >= a->size()) {
      why = "index " + std::to_string(step.index) + " is beyond '" + walked + "' (" + std::to_string(a->size()) +
            " elements)";
      return nullptr;
    }
    walked += "[" + std::to_string(step.index) + "]";
    n = a->get(step.index);
  }
  return n;
}

double number_of(const toml::node& n) {
  return n.is_integer() ? static_cast<double>(n.as_integer()->get()) : n.as_floating_point()->get();
}

/// Sets the number (or array) at path p under root, which find_node has found before.
template <typename V> void set_node(toml::table& root, const KeyPath& p, V&& value) {
  toml::node* n = &root;
  for (std::size_t i = 0; n && i + 1 < p.steps.size(); ++i) {
    const KeyPath::Step& step = p.steps[i];
    if (!step.key.empty()) {
      toml::table* t = n->as_table();
      n = t ? t->get(step.key) : nullptr;
    } else {
      toml::array* a = n->as_array();
      n = a ? a->get(step.index) : nullptr;
    }
  }
  if (!n || p.steps.empty()) return;
  const KeyPath::Step& last = p.steps.back();
  if (!last.key.empty()) {
    if (toml::table* t = n->as_table()) t->insert_or_assign(last.key, std::forward<V>(value));
  } else if (toml::array* a = n->as_array(); a && last.index < a->size()) {
    a->replace(a->cbegin() + static_cast<std::ptrdiff_t>(last.index), std::forward<V>(value));
  }
}

bool overlaps(const std::string& a, const std::string& b) {
  auto under = [](const std::string& x, const std::string& y) { return x.size() > y.size() && x.compare(0, y.size(), y) == 0 && (x[y.size()] == '[' || x[y.size()] == '.'); };
  return a == b || under(a, b) || under(b, a);
}

/// The scenario keys a dispersion writes (a rotation writes the attitude in either form).
std::vector<std::string> written_keys(const Dispersion& d) {
  if (d.distribution == Distribution::uniform_rotation) return {"initial.angles_deg", "initial.quaternion", "initial.attitude"};
  return {d.key};
}

}  // namespace

std::optional<KeyPath> parse_key_path(const std::string& key) {
  KeyPath p;
  std::size_t i = 0;
  const std::size_t n = key.size();
  while (i < n) {
    std::size_t j = i;
    while (j < n && key[j] != '.' && key[j] != '[') ++j;
    if (j == i) return std::nullopt;  // an empty key
    p.steps.push_back({key.substr(i, j - i), 0});
    while (j < n && key[j] == '[') {
      std::size_t k = j + 1;
      std::size_t idx = 0;
      while (k < n && key[k] >= '0' && key[k] <= '9' && k - j <= 6) idx = idx * 10 + std::size_t(key[k++] - '0');
      if (k == j + 1 || k >= n || key[k] != ']') return std::nullopt;
      p.steps.push_back({std::string(), idx});
      j = k + 1;
    }
    if (j < n) {
      if (key[j] != '.' || j + 1 == n) return std::nullopt;
      ++j;
    }
    i = j;
  }
  if (p.steps.empty()) return std::nullopt;
  return p;
}

std::optional<DispersionPlan> DispersionPlan::make(const CampaignSpec& spec, const std::string& base_text,
                                                   std::string& error) {
  DispersionPlan plan;
  plan.seed_ = spec.seed;
  try {
    plan.base_table_ = toml::parse(base_text, spec.scenario_path);
  } catch (const toml::parse_error& e) {
    const host::LoadResult r = host::parse_scenario(base_text, spec.scenario_path);
    error = r.error.empty() ? spec.scenario_path + ": TOML syntax error: " + std::string(e.description()) : r.error;
    return std::nullopt;
  }
  host::LoadResult loaded = host::load_scenario_table(plan.base_table_, spec.scenario_path);
  if (!loaded.ok()) {
    error = loaded.error;
    return std::nullopt;
  }
  plan.base_ = *loaded.scenario;
  for (std::size_t i = 0; i < spec.dispersions.size(); ++i) {
    const Dispersion& d = spec.dispersions[i];
    auto fail = [&](const std::string& what) {
      error = d.where + ": key '" + d.name + ".key': '" + d.key + "': " + what;
      return std::nullopt;
    };
    for (std::size_t j = 0; j < i; ++j) {
      for (const std::string& a : written_keys(d))
        for (const std::string& b : written_keys(spec.dispersions[j]))
          if (overlaps(a, b)) return fail("overlaps " + spec.dispersions[j].name + " ('" + spec.dispersions[j].key + "')");
    }
    Bound b;
    b.d = d;
    b.first_column = plan.columns_.size();
    if (d.distribution == Distribution::uniform_rotation) {
      const Vec4<double> q = plan.base_.params.q_OB / plan.base_.params.q_OB.cwiseAbs().maxCoeff();
      const Vec4<double> u = q / q.norm();
      b.base_q = {u(0), u(1), u(2), u(3)};
      for (int k = 0; k < 4; ++k) plan.columns_.push_back("initial.quaternion[" + std::to_string(k) + "]");
      plan.columns_.push_back("initial.attitude.offset_deg");
      plan.bound_.push_back(b);
      continue;
    }
    const std::optional<KeyPath> path = parse_key_path(d.key);
    if (!path) return fail("not a key path (write table.key or table.key[i])");
    b.path = *path;
    std::string why;
    const toml::node* n = find_node(plan.base_table_, b.path, why);
    if (!n) return fail(why + " in " + spec.scenario_path);
    if (d.distribution == Distribution::uniform_direction) {
      const toml::array* a = n->as_array();
      if (!a || a->size() != 3) return fail("uniform_direction needs a vector of 3 numbers in " + spec.scenario_path);
      for (std::size_t k = 0; k < 3; ++k) {
        if (!(*a)[k].is_number()) return fail("uniform_direction needs a vector of 3 numbers in " + spec.scenario_path);
        b.base_vector[k] = number_of((*a)[k]);
      }
      const double len = std::sqrt(b.base_vector[0] * b.base_vector[0] + b.base_vector[1] * b.base_vector[1] +
                                   b.base_vector[2] * b.base_vector[2]);
      if (!(len > 0.0)) return fail("the base vector is zero in " + spec.scenario_path + ": it has no direction to disperse");
      for (int k = 0; k < 3; ++k) plan.columns_.push_back(d.key + "[" + std::to_string(k) + "]");
      plan.columns_.push_back(d.key + ".offset_deg");
    } else {
      if (!n->is_number()) return fail("is not a number in " + spec.scenario_path + " (a vector component is written key[i])");
      b.base_value = number_of(*n);
      plan.columns_.push_back(d.key);
    }
    plan.bound_.push_back(b);
  }
  return plan;
}

std::vector<double> DispersionPlan::draw(std::uint64_t run) const {
  std::vector<double> v(columns_.size());
  for (std::size_t i = 0; i < bound_.size(); ++i) {
    const Bound& b = bound_[i];
    const std::array<double, 4> u = uniforms(seed_, run, i, 0);
    double* out = v.data() + b.first_column;
    switch (b.d.distribution) {
      case Distribution::normal:
        out[0] = b.d.mean.value_or(b.base_value) + b.d.sigma * standard_normal(u[0], u[1]);
        break;
      case Distribution::uniform:
        out[0] = uniform_between(b.d.low, b.d.high, u[0]);
        break;
      case Distribution::uniform_direction: {
        const std::array<double, 3>& m = b.base_vector;
        const double len = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
        const std::array<double, 3> e = direction_in_cone({m[0] / len, m[1] / len, m[2] / len}, b.d.cone_deg * kDeg, u[0], u[1]);
        for (int k = 0; k < 3; ++k) out[k] = len * e[std::size_t(k)];
        const double c = (e[0] * m[0] + e[1] * m[1] + e[2] * m[2]) / len;
        const double s = std::sqrt(std::fmax(0.0, (1.0 - c) * (1.0 + c)));
        out[3] = std::atan2(s, c) / kDeg;
        break;
      }
      case Distribution::uniform_rotation: {
        const std::array<double, 4> dq = rotation_in_cone(b.d.cone_deg * kDeg, u[0], u[1], u[2]);
        const Vec4<double> q = quaternion_multiply<double>(Vec4<double>(b.base_q[0], b.base_q[1], b.base_q[2], b.base_q[3]),
                                                           Vec4<double>(dq[0], dq[1], dq[2], dq[3]));
        for (int k = 0; k < 4; ++k) out[k] = q(k);
        out[4] = 2.0 * std::atan2(std::sqrt(dq[1] * dq[1] + dq[2] * dq[2] + dq[3] * dq[3]), dq[0]) / kDeg;
        break;
      }
    }
  }
  return v;
}

toml::table DispersionPlan::table(const std::vector<double>& drawn) const {
  toml::table t = base_table_;
  for (const Bound& b : bound_) {
    const double* in = drawn.data() + b.first_column;
    switch (b.d.distribution) {
      case Distribution::normal:
      case Distribution::uniform:
        set_node(t, b.path, in[0]);
        break;
      case Distribution::uniform_direction:
        set_node(t, b.path, toml::array{in[0], in[1], in[2]});
        break;
      case Distribution::uniform_rotation: {
        toml::table* initial = t.get("initial") ? t.get("initial")->as_table() : nullptr;
        if (!initial) break;  // the base loaded, so [initial] is there
        initial->erase("angles_deg");
        initial->insert_or_assign("quaternion", toml::array{in[0], in[1], in[2], in[3]});
        break;
      }
    }
  }
  return t;
}

host::LoadResult DispersionPlan::scenario(const std::vector<double>& drawn, const std::string& source) const {
  return host::load_scenario_table(table(drawn), source);
}

}  // namespace attsim::campaign
