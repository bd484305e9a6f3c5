// campaign_bench.cpp — throughput of `attsim campaign` on one machine (docs/campaigns.md, make bench).
//
//   attsim_bench_campaign CAMPAIGN.toml RUNS OUT.json
// Over the first RUNS runs of the campaign (host/examples/campaign/tumble_campaign.toml in make bench):
//   overhead    per run, the wall time of the draws and scenario set-up, and of formatting and writing
//               the summary row, against the time of the simulation itself (one thread, in turn);
//   threads     the engine's wall time on 1 and 2 threads (dynamic distribution): runs/s, steps/s per core;
//   schedule    static (worker w takes runs w, w + n, …) against dynamic on 2 threads, with the runs
//               stopping early once settled (unequal lengths) and running their full duration.
// Wall times are medians of three repetitions; shards go to a temporary directory.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "campaign/campaign_dir.hpp"
#include "campaign/campaign_spec.hpp"
#include "campaign/dispersion.hpp"
#include "campaign/engine.hpp"
#include "campaign/run.hpp"
#include "campaign/summary_table.hpp"

using namespace attsim::campaign;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double median3(double a, double b, double c) { return std::max(std::min(a, b), std::min(std::max(a, b), c)); }

struct Timed {
  double wall_s;
  std::uint64_t steps;
};

Timed engine(const CampaignWork& w, std::uint64_t runs, unsigned threads, Schedule schedule, const std::string& dir) {
  std::vector<std::uint64_t> todo(runs);
  for (std::uint64_t i = 0; i < runs; ++i) todo[i] = i;
  std::atomic<bool> stop{false};
  double t[3];
  std::uint64_t steps = 0;
  for (int rep = 0; rep < 3; ++rep) {
    std::filesystem::remove_all(dir);
    const auto t0 = Clock::now();
    const EngineResult r = run_campaign_runs(w, todo, threads, schedule, dir, "bench", stop, [](std::uint64_t, std::uint64_t) {});
    t[rep] = seconds_since(t0);
    steps = r.steps;
  }
  return {median3(t[0], t[1], t[2]), steps};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: attsim_bench_campaign CAMPAIGN.toml RUNS OUT.json\n");
    return 2;
  }
  const CampaignLoad load = load_campaign_file(argv[1]);
  if (!load.ok()) {
    std::fprintf(stderr, "%s\n", load.error.c_str());
    return 1;
  }
  CampaignSpec spec = *load.spec;
  const std::uint64_t runs = std::min<std::uint64_t>(std::stoull(argv[2]), spec.runs);
  std::ifstream in(spec.scenario_path);
  std::ostringstream text;
  text << in.rdbuf();
  std::string error;
  const std::optional<DispersionPlan> plan = DispersionPlan::make(spec, text.str(), error);
  if (!plan) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  const SummaryTable table(plan->columns(), spec.metrics);
  const std::string dir = (std::filesystem::temp_directory_path() / ("attsim_bench_campaign_" + std::to_string(getpid()))).string();

  // Overhead: each part of a run timed in turn, full-length runs.
  spec.settle.stop_when_settled = false;
  double setup_s = 0.0, sim_s = 0.0, row_s = 0.0;
  std::uint64_t sim_steps = 0;
  {
    ShardWriter shard;
    if (!shard.open(dir + "-overhead", "bench", table.header(), error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
    for (std::uint64_t k = 0; k < runs; ++k) {
      auto t0 = Clock::now();
      const std::vector<double> drawn = plan->draw(k);
      const attsim::host::LoadResult r = plan->scenario(drawn, "run");
      setup_s += seconds_since(t0);
      t0 = Clock::now();
      RunOutcome out = r.ok() ? run_scenario(*r.scenario, spec.settle, nullptr) : RunOutcome{};
      sim_s += seconds_since(t0);
      sim_steps += out.steps;
      t0 = Clock::now();
      shard.write(table.row(k, out, drawn));
      row_s += seconds_since(t0);
    }
  }
  std::filesystem::remove_all(dir + "-overhead");

  const CampaignWork w{spec, *plan, table};
  const Timed full1 = engine(w, runs, 1, Schedule::dynamic, dir);
  const Timed full2 = engine(w, runs, 2, Schedule::dynamic, dir);
  const Timed full2s = engine(w, runs, 2, Schedule::static_cyclic, dir);
  spec.settle.stop_when_settled = true;
  const CampaignWork we{spec, *plan, table};
  const Timed early1 = engine(we, runs, 1, Schedule::dynamic, dir);
  const Timed early2d = engine(we, runs, 2, Schedule::dynamic, dir);
  const Timed early2s = engine(we, runs, 2, Schedule::static_cyclic, dir);
  std::filesystem::remove_all(dir);

  const double per_run_sim_us = 1e6 * sim_s / double(runs);
  const double overhead_us = 1e6 * (setup_s + row_s) / double(runs);
  std::FILE* f = std::fopen(argv[3], "w");
  if (!f) return 1;
  std::fprintf(f,
               "{\n \"campaign\": \"%s\", \"runs\": %llu,\n"
               " \"overhead\": {\"setup_us_per_run\": %.3f, \"summary_us_per_run\": %.3f, \"simulation_us_per_run\": %.3f,"
               " \"steps_per_run\": %.1f, \"ns_per_step\": %.3f, \"overhead_fraction\": %.6f},\n"
               " \"full_runs\": {\"threads1_s\": %.4f, \"threads2_dynamic_s\": %.4f, \"threads2_static_s\": %.4f, \"steps\": %llu},\n"
               " \"early_stop\": {\"threads1_s\": %.4f, \"threads2_dynamic_s\": %.4f, \"threads2_static_s\": %.4f, \"steps\": %llu}\n}\n",
               argv[1], static_cast<unsigned long long>(runs), 1e6 * setup_s / double(runs), 1e6 * row_s / double(runs),
               per_run_sim_us, double(sim_steps) / double(runs), 1e9 * sim_s / double(sim_steps), overhead_us / per_run_sim_us,
               full1.wall_s, full2.wall_s, full2s.wall_s, static_cast<unsigned long long>(full1.steps), early1.wall_s,
               early2d.wall_s, early2s.wall_s, static_cast<unsigned long long>(early1.steps));
  std::fclose(f);
  return 0;
}
