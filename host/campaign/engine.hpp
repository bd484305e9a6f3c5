// engine.hpp — a list of runs spread over a pool of std::threads, each writing its own shard.
//
// Dynamic distribution: each worker takes the next run from a shared atomic counter when it finishes
// one, so runs of unequal length (a run that settles early stops early) keep every worker busy. The
// static alternative (worker w takes runs w, w + n, w + 2n, …) is kept for the bench, which measures
// both (docs/campaigns.md has the figures). Across MPI ranks the list is split statically before it
// reaches the engine (campaign_command.cpp). A run's row does not depend on the worker that made it.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "campaign/campaign_spec.hpp"
#include "campaign/dispersion.hpp"
#include "campaign/summary_table.hpp"

namespace attsim::campaign {

/// How runs are handed to workers.
enum class Schedule { dynamic, static_cyclic };

/// What one call of run_campaign_runs did.
struct EngineResult {
  std::uint64_t recorded = 0;   //!< rows written
  std::uint64_t failed = 0;     //!< of which not ok
  std::uint64_t steps = 0;      //!< simulator steps taken
  bool interrupted = false;     //!< a stop request ended it early
  std::string error;            //!< a worker could not write its shard (the first such message)
};

/// The campaign's fixed parts a worker reads.
struct CampaignWork {
  const CampaignSpec& spec;
  const DispersionPlan& plan;
  const SummaryTable& table;
};

/// One run: drawn values, scenario, simulation, its row.
std::string run_row(const CampaignWork& w, std::uint64_t index, const std::atomic<bool>* stop, RunOutcome& out);

/// Runs `todo` on `threads` workers, each appending to dir/shards/<stem>-<worker>.csv; progress(recorded,
/// failed) is called from the calling thread about ten times a second and once at the end.
EngineResult run_campaign_runs(const CampaignWork& w, const std::vector<std::uint64_t>& todo, unsigned threads,
                               Schedule schedule, const std::string& dir, const std::string& stem,
                               const std::atomic<bool>& stop,
                               const std::function<void(std::uint64_t, std::uint64_t)>& progress);

}  // namespace attsim::campaign
