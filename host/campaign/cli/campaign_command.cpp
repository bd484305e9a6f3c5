// campaign_command.cpp — `attsim campaign CAMPAIGN.toml [-o DIR] [--threads N] [--resume] [--runs A:B]
// [--rerun K -o run.csv]`: a Monte Carlo campaign over dispersions of a base scenario (docs/campaigns.md).
//
// One process: the runs spread over a std::thread pool. Under an MPI launcher (mpirun, srun) with a
// binary built with MPI: rank r of P takes every P-th run still to do (static, no master rank; each
// rank's threads share its runs dynamically), rank 0 decides what is to do and merges at the end. Every
// worker appends to its own shard; summary.csv and manifest.json are written by rank 0 from the shards.
#include "campaign/cli/campaign_command.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>

#include "campaign/campaign_dir.hpp"
#include "campaign/campaign_spec.hpp"
#include "campaign/dispersion.hpp"
#include "campaign/engine.hpp"
#include "campaign/mpi_world.hpp"
#include "cli/atomic_file.hpp"
#include "cli/cli_support.hpp"
#include "cli/interrupt.hpp"
#include "cli/plots.hpp"
#include "cli/progress_bar.hpp"
#include "cli/trajectory_csv.hpp"
#include "version.hpp"

namespace attsim::cli {
namespace {

using namespace attsim::campaign;
namespace fs = std::filesystem;

constexpr const char* kVerb = "campaign";
constexpr int kExitInterrupted = 130;  //!< 128 + SIGINT, what a shell reports for an interrupted process

bool read_bytes(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream b;
  b << in.rdbuf();
  out = b.str();
  return !in.bad();
}

/// [a, b) from "A:B" within [0, runs), or fails.
std::pair<std::uint64_t, std::uint64_t> parse_range(const std::string& s, std::uint64_t runs) {
  if (s.empty()) return {0, runs};
  const std::size_t colon = s.find(':');
  // Each side all decimal digits (no sign, no space), converted by strtoull with its range check.
  const auto number = [](const std::string& t, unsigned long long& v) {
    if (t.empty() || t.find_first_not_of("0123456789") != std::string::npos) return false;
    errno = 0;
    char* end = nullptr;
    v = std::strtoull(t.c_str(), &end, 10);
    return errno == 0 && end == t.c_str() + t.size();
  };
  unsigned long long a = 0, b = 0;
  if (colon == std::string::npos || !number(s.substr(0, colon), a) || !number(s.substr(colon + 1), b) || !(a < b) ||
      b > runs) {
    fail(kVerb, "--runs " + s + ": expected A:B with 0 <= A < B <= " + std::to_string(runs) + " (the runs of the campaign)");
  }
  return {a, b};
}

/// The column each dispersion is plotted against: its value, or its offset angle.
std::vector<std::pair<std::string, std::string>> plot_columns(const CampaignSpec& spec, const DispersionPlan& plan) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t col = 0;
  for (const Dispersion& d : spec.dispersions) {
    switch (d.distribution) {
      case Distribution::normal:
      case Distribution::uniform: out.emplace_back(d.key, plan.columns()[col]); col += 1; break;
      case Distribution::uniform_direction: out.emplace_back(d.key, plan.columns()[col + 3]); col += 4; break;
      case Distribution::uniform_rotation: out.emplace_back(d.key, plan.columns()[col + 4]); col += 5; break;
    }
  }
  return out;
}

/// `--rerun K -o run.csv`: run K again, its trajectory to the CSV, its summary row to standard output.
void rerun(const CampaignOptions& o, const CampaignSpec& spec, const DispersionPlan& plan, const SummaryTable& table) {
  const long long given = *o.rerun;
  if (given < 0 || static_cast<std::uint64_t>(given) >= spec.runs) {
    fail(kVerb, "--rerun " + std::to_string(given) + ": must be a run index 0 to " + std::to_string(spec.runs - 1));
  }
  if (o.output.empty()) fail(kVerb, "--rerun needs -o FILE.csv for the run's trajectory");
  const auto k = static_cast<std::uint64_t>(given);
  const std::vector<double> drawn = plan.draw(k);
  const host::LoadResult r = plan.scenario(drawn, spec.scenario_path + " (run " + std::to_string(k) + ")");
  if (!r.ok()) fail(kVerb, "run " + std::to_string(k) + " is invalid: " + r.error);
  AtomicFile file;
  if (!file.open(o.output)) fail(kVerb, file.error());
  const host::Scenario& sc = *r.scenario;
  write_trajectory_header(file.stream(), sc.passive.rods.enabled ? sc.passive.rods.count : 0);
  const RunOutcome out =
      run_scenario(sc, spec.settle, [] { return interrupt_signal() != 0; },
                   [&](const host::RunReport& report) { write_trajectory_row(file.stream(), report); });
  // Stopped or not, a signal leaves run.csv as it was: the temporary goes with `file` as fail() unwinds.
  fail_if_interrupted(kVerb, "nothing was written (" + o.output + " left as it was)");
  if (!file.commit()) fail(kVerb, file.error());
  std::printf("%s\n%s\n", table.header().c_str(), table.row(k, out, drawn).c_str());
  std::fflush(stdout);
}

/// Whether paths a and b name one file: the same path, or two paths to one file.
bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return fs::path(a).lexically_normal() == fs::path(b).lexically_normal() || fs::equivalent(a, b, ec);
}

/// Why the campaign `recorded` in dir is not the one `now` describes (another campaign file, or its file
/// or base scenario edited since), or empty when it is this one.
std::string not_this_campaign(const std::string& dir, const Manifest& recorded, const Manifest& now) {
  const auto sha = [](const std::string& then_hex, const std::string& now_hex) {
    return "SHA-256 " + then_hex.substr(0, 12) + "… then, " + now_hex.substr(0, 12) + "… now";
  };
  if (recorded.campaign_sha256 != now.campaign_sha256) {
    if (!same_file(recorded.campaign_file, now.campaign_file)) {
      return dir + " holds a different campaign (" + recorded.campaign_file + ", not " + now.campaign_file +
             "): not resumed; choose another -o";
    }
    return dir + " holds a campaign whose file differed (" + now.campaign_file + " has changed since; " +
           sha(recorded.campaign_sha256, now.campaign_sha256) + "): not resumed";
  }
  if (recorded.scenario_sha256 != now.scenario_sha256) {
    return dir + " holds a campaign whose base scenario differed (" + now.scenario_file + " has changed since; " +
           sha(recorded.scenario_sha256, now.scenario_sha256) + "): not resumed";
  }
  return "";
}

/// Rank 0: checks DIR against the campaign, writes the manifest, returns the runs to do in [a, b).
std::vector<std::uint64_t> prepare(const CampaignOptions& o, const std::string& dir, const Manifest& base_manifest,
                                   const SummaryTable& table, std::pair<std::uint64_t, std::uint64_t> range,
                                   std::string& error) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    error = dir + ": cannot create the output directory (" + ec.message() + ")";
    return {};
  }
  Manifest recorded;
  const bool had = read_manifest_identity(dir, recorded, error);
  if (!error.empty()) return {};
  if (had) {
    error = not_this_campaign(dir, recorded, base_manifest);
    if (!error.empty()) return {};
    if (!o.resume) {
      error = dir + " holds this campaign already: --resume runs what is missing, or choose another -o";
      return {};
    }
  } else {
    std::error_code e2;
    if (fs::exists(fs::path(dir) / "shards", e2)) {
      error = dir + "/shards exists without a manifest.json: not a directory this campaign wrote";
      return {};
    }
  }
  ShardContents c;
  if (!read_shards(dir, table.header(), c, error)) return {};
  Manifest m = base_manifest;
  m.done = done_ranges(c.rows);
  m.failed = c.failed;
  if (!write_manifest(dir, m, error)) return {};
  std::vector<std::uint64_t> todo;
  for (std::uint64_t i = range.first; i < range.second; ++i)
    if (!c.rows.count(i)) todo.push_back(i);
  return todo;
}

std::string encode(const std::vector<std::uint64_t>& v) {
  std::string s;
  for (std::uint64_t x : v) s += std::to_string(x) + "\n";
  return s;
}

std::vector<std::uint64_t> decode(const std::string& s) {
  std::vector<std::uint64_t> v;
  std::istringstream in(s);
  unsigned long long x = 0;
  while (in >> x) v.push_back(x);
  return v;
}

}  // namespace

void run_campaign(const CampaignOptions& o) {
  MpiWorld world;
  const bool root = world.rank() == 0;
  // Every rank reads the same files; only rank 0 speaks.
  auto fail_all = [&](const std::string& why, int code = kExitFailure) {
    if (root) fail(kVerb, why, code);
    end_verb(code);
  };
  const CampaignLoad load = load_campaign_file(o.file);
  if (!load.ok()) fail_all(load.error);
  const CampaignSpec& spec = *load.spec;
  std::string campaign_bytes, scenario_bytes, error;
  if (!read_bytes(spec.path, campaign_bytes)) fail_all(spec.path + ": cannot read the campaign file");
  if (!read_bytes(spec.scenario_path, scenario_bytes)) {
    fail_all(spec.path + ": key 'campaign.scenario': cannot read the base scenario " + spec.scenario_path);
  }
  const std::optional<DispersionPlan> plan = DispersionPlan::make(spec, scenario_bytes, error);
  if (!plan) fail_all(error);
  const SummaryTable table(plan->columns(), spec.metrics);
  if (o.rerun) {
    if (root) rerun(o, spec, *plan, table);
    return;
  }
  const std::string dir = o.output.empty() ? "out/campaign" : o.output;
  const auto range = parse_range(o.runs, spec.runs);
  Manifest manifest;
  manifest.campaign_file = spec.path;
  manifest.campaign_sha256 = sha256_hex(campaign_bytes);
  manifest.scenario_file = spec.scenario_path;
  manifest.scenario_sha256 = sha256_hex(scenario_bytes);
  manifest.version = host::version();
  manifest.git_revision = host::git_revision();
  manifest.seed = spec.seed;
  manifest.runs = spec.runs;
  manifest.duration_s = plan->base().run.duration;
  manifest.dispersions = plot_columns(spec, *plan);

  std::string todo_text = "E";
  if (root) {
    const std::vector<std::uint64_t> todo = prepare(o, dir, manifest, table, range, error);
    todo_text = error.empty() ? "T" + encode(todo) : "E" + error;
  }
  world.broadcast(todo_text);
  if (todo_text[0] == 'E') fail_all(todo_text.substr(1));
  const std::vector<std::uint64_t> all = decode(todo_text.substr(1));
  std::vector<std::uint64_t> mine;
  for (std::size_t i = static_cast<std::size_t>(world.rank()); i < all.size(); i += static_cast<std::size_t>(world.size())) {
    mine.push_back(all[i]);
  }
  const unsigned threads = o.threads > 0 ? o.threads : (world.active() ? 1u : std::max(1u, std::thread::hardware_concurrency()));
  char host_name[256] = "host";
  gethostname(host_name, sizeof host_name - 1);
  const std::string stem = std::string(host_name) + "-" + std::to_string(getpid());

  EngineResult r;
  {
    // SIGINT/SIGTERM (cli/interrupt.hpp) reach the workers through `stop`, polled between reports; the
    // progress callback, on this thread about ten times a second, raises it.
    std::atomic<bool> stop{interrupt_signal() != 0};
    ProgressBar bar("campaign", root && !o.quiet);
    const CampaignWork work{spec, *plan, table};
    const std::uint64_t total = mine.size();
    r = run_campaign_runs(work, mine, threads, Schedule::dynamic, dir, stem, stop,
                          [&](std::uint64_t done, std::uint64_t failed) {
                            if (interrupt_signal() != 0) stop = true;
                            bar.update(done, total,
                                       std::to_string(done) + "/" + std::to_string(total) + " runs" +
                                           (world.active() ? " on rank 0" : "") + ", " + std::to_string(failed) +
                                           " failed, " + ProgressBar::eta(done, total, bar.elapsed_s()));
                          });
    bar.finish();
  }
  if (!r.error.empty()) std::fprintf(stderr, "attsim campaign: %s\n", r.error.c_str());
  const std::uint64_t errors = world.sum(r.error.empty() ? 0 : 1);
  const std::uint64_t interrupted = world.sum(r.interrupted ? 1 : 0);
  world.barrier();
  if (!root) {
    if (errors > 0) end_verb(kExitFailure);
    if (interrupted > 0) end_verb(kExitInterrupted);
    return;
  }
  ShardContents c;
  if (!read_shards(dir, table.header(), c, error)) fail(kVerb, error);
  manifest.done = done_ranges(c.rows);
  manifest.failed = c.failed;
  if (!write_manifest(dir, manifest, error)) fail(kVerb, error);
  if (!write_summary(dir, table.header(), c, error)) fail(kVerb, error);
  const std::string counts = std::to_string(c.rows.size()) + " of " + std::to_string(spec.runs) + " runs recorded (" +
                             std::to_string(c.failed) + " not ok) in " + dir;
  if (errors > 0) fail(kVerb, "a worker could not write its shard; " + counts);
  if (interrupted > 0) {
    fail_if_interrupted(kVerb, counts + "; --resume runs the rest");
    fail(kVerb, "interrupted on another rank; " + counts + "; --resume runs the rest", kExitInterrupted);
  }
  const bool wanted = !o.no_plot && !c.rows.empty();
  std::string note;
  const std::string csv = (fs::path(dir) / "summary.csv").string(), png = (fs::path(dir) / "summary.png").string();
  const bool plotted = draw_plot_if(kVerb, wanted, "campaign_summary.py", csv, png, note);
  if (wanted && !plotted && interrupt_signal() == 0) std::fprintf(stderr, "attsim campaign: %s\n", note.c_str());
  const std::string written = "; written: summary.csv, manifest.json";
  fail_if_interrupted(kVerb, counts + written + (plotted ? ", summary.png" : " (no plot)"));
  std::printf("attsim campaign: %s\n", counts.c_str());
  std::fflush(stdout);
}

}  // namespace attsim::cli
