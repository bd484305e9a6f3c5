// dispersion.hpp — a campaign's dispersions applied to its base scenario.
//
// The base scenario is kept as its parsed TOML table. A run's scenario is that table with each drawn
// value set at its key path, read by the scenario loader (host/scenario/scenario_table.hpp): so every
// check, and every error naming a key, is the loader's, and a drawn set the loader refuses is a run
// status, not a crash. Columns of the drawn values, per dispersion:
//   normal, uniform        one column, the key (e.g. satellite.inertia[0]);
//   uniform_direction      K[0], K[1], K[2]: the base vector's length along the drawn direction, and
//                          K.offset_deg, the drawn angle from the base direction;
//   uniform_rotation       initial.quaternion[0..3] (q_OB = q_base ⊗ dq, written in place of the base's
//                          angles_deg or quaternion), and initial.attitude.offset_deg, the angle of dq.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "campaign/campaign_spec.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scenario_loader.hpp"

namespace attsim::campaign {

/// A scenario path: table keys and array indices in the order walked ("satellite.inertia[0]",
/// "torques.hysteresis_rod[1].volume").
struct KeyPath {
  struct Step {
    std::string key;        //!< a table's key, empty for an index
    std::size_t index = 0;  //!< an array's element, when key is empty
  };
  std::vector<Step> steps;  //!< e.g. {"satellite"}, {"inertia"}, {"", 0}
};

/// Parses "a.b[i][j].c…" (a key first; an index follows a key or an index); nullopt when malformed.
std::optional<KeyPath> parse_key_path(const std::string& key);

/// The dispersions of a campaign bound to its base scenario.
class DispersionPlan {
 public:
  /// Binds `spec`'s dispersions to the base scenario text; on failure `error` names the dispersion key.
  static std::optional<DispersionPlan> make(const CampaignSpec& spec, const std::string& base_text,
                                            std::string& error);

  /// Column names of the drawn values, in order.
  const std::vector<std::string>& columns() const { return columns_; }

  /// The drawn values of run `run` (one per column).
  std::vector<double> draw(std::uint64_t run) const;

  /// The base table with `drawn` set at the dispersions' keys, loaded as a scenario named `source`.
  host::LoadResult scenario(const std::vector<double>& drawn, const std::string& source) const;

  /// The base table with `drawn` set at the dispersions' keys.
  toml::table table(const std::vector<double>& drawn) const;

  /// The base scenario as loaded.
  const host::Scenario& base() const { return base_; }

 private:
  struct Bound {
    Dispersion d;                          //!< as in the campaign file
    KeyPath path;                          //!< where its value goes
    double base_value = 0.0;               //!< normal/uniform: the base's number
    std::array<double, 3> base_vector{};   //!< uniform_direction: the base's vector
    std::array<double, 4> base_q{};        //!< uniform_rotation: q_OB of the base, unit
    std::size_t first_column = 0;          //!< its first column in draw()
  };

  DispersionPlan() = default;

  std::uint64_t seed_ = 0;
  toml::table base_table_;
  host::Scenario base_;
  std::vector<Bound> bound_;
  std::vector<std::string> columns_;
};

}  // namespace attsim::campaign
