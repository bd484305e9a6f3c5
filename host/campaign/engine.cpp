// engine.cpp — see engine.hpp.
#include "campaign/engine.hpp"

#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "campaign/campaign_dir.hpp"

namespace attsim::campaign {

std::string run_row(const CampaignWork& w, std::uint64_t index, const std::atomic<bool>* stop, RunOutcome& out) {
  const std::vector<double> drawn = w.plan.draw(index);
  const host::LoadResult r = w.plan.scenario(drawn, w.spec.scenario_path + " (run " + std::to_string(index) + ")");
  if (!r.ok()) {
    out = RunOutcome{};
    out.status = RunStatus::invalid;
    out.detail = r.error;
  } else {
    out = run_scenario(*r.scenario, w.spec.settle,
                       [stop] { return stop != nullptr && stop->load(std::memory_order_relaxed); });
  }
  return w.table.row(index, out, drawn);
}

EngineResult run_campaign_runs(const CampaignWork& w, const std::vector<std::uint64_t>& todo, unsigned threads,
                               Schedule schedule, const std::string& dir, const std::string& stem,
                               const std::atomic<bool>& stop,
                               const std::function<void(std::uint64_t, std::uint64_t)>& progress) {
  if (threads == 0) threads = 1;
  std::atomic<std::uint64_t> next{0}, recorded{0}, failed{0}, steps{0};
  std::atomic<bool> interrupted{false}, broken{false};
  std::mutex error_mutex;
  std::string error;
  auto worker = [&](unsigned id) {
    ShardWriter shard;
    std::string e;
    if (!shard.open(dir, stem + "-" + std::to_string(id), w.table.header(), e)) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (error.empty()) error = e;
      broken = true;
      return;
    }
    for (std::uint64_t k = id;; k += threads) {
      const std::uint64_t i = schedule == Schedule::dynamic ? next.fetch_add(1) : k;
      if (i >= todo.size() || broken.load()) return;
      if (stop.load()) {
        interrupted = true;
        return;
      }
      RunOutcome out;
      const std::string row = run_row(w, todo[i], &stop, out);
      if (out.status == RunStatus::interrupted) {
        interrupted = true;
        return;
      }
      if (!shard.write(row)) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (error.empty()) {
          error = dir;
          error.append("/shards/").append(stem).append("-").append(std::to_string(id)).append(".csv: cannot write a row");
        }
        broken = true;
        return;
      }
      steps += out.steps;
      if (out.status != RunStatus::ok) ++failed;
      ++recorded;
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) pool.emplace_back(worker, t);
  std::mutex done_mutex;
  std::condition_variable done_cv;
  bool finished = false;
  std::thread joiner([&] {
    for (std::thread& t : pool) t.join();
    std::lock_guard<std::mutex> lock(done_mutex);
    finished = true;
    done_cv.notify_all();
  });
  {
    std::unique_lock<std::mutex> lock(done_mutex);
    while (!done_cv.wait_for(lock, std::chrono::milliseconds(100), [&] { return finished; })) {
      progress(recorded.load(), failed.load());
    }
  }
  joiner.join();
  progress(recorded.load(), failed.load());
  EngineResult r;
  r.recorded = recorded;
  r.failed = failed;
  r.steps = steps;
  r.interrupted = interrupted;
  r.error = error;
  return r;
}

}  // namespace attsim::campaign
