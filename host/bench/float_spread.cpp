// float_spread.cpp — the float build's attitude error as the random quantity it is.
//
// A float run's error after many steps is rounding noise grown by the dynamics: initial attitudes that
// differ by about the float resolution (here: the scenario's attitude turned by k · 1.7e-7 rad about
// body y, k = 0 .. runs−1) give errors that differ several-fold. For each such run, against its own
// checked reference (host/cli/comparison.hpp): the maximum attitude error of the float simulator and of
// the float floor (float right-hand side, long double state and update); then the median, mean and
// largest of each over the runs. Run k = 0 is the scenario itself, what `attsim compare` reports.
// Usage: attsim_bench_float_spread [--runs N] [SCENARIO.toml]   (N = 48 by default)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numeric>
#include <vector>

#include "attsim/math/quaternion.hpp"
#include "cli/comparison.hpp"
#include "scenario/scenario_loader.hpp"

namespace {

using namespace attsim;

constexpr double turn_step_rad = 1.7e-7;  //!< [rad] between neighbouring runs' initial attitudes

struct Summary {
  double median, mean, max;
};

Summary summarise(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  const double median = n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  return {median, std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(n), v.back()};
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 48;
  const char* file = nullptr;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc) {
      runs = std::atoi(argv[++i]);
    } else {
      file = argv[i];
    }
  }
  if (runs < 1) {
    std::fprintf(stderr, "attsim_bench_float_spread: --runs must be a positive count\n");
    return 1;
  }
  host::Scenario base = host::default_scenario();
  if (file != nullptr) {
    host::LoadResult r = host::load_scenario_file(file);
    if (!r.scenario) {
      std::fprintf(stderr, "attsim_bench_float_spread: %s: cannot load\n", file);
      return 1;
    }
    base = *r.scenario;
  }
  std::printf("%s, %d runs, initial attitudes %.1e rad apart\n%4s %14s %14s\n", base.source.c_str(), runs,
              turn_step_rad, "k", "float", "float floor");
  std::vector<double> fl, floor;
  for (int k = 0; k < runs; ++k) {
    host::Scenario s = base;
    const double half = 0.5 * turn_step_rad * k;
    const Vec4<double> turn(std::cos(half), 0.0, std::sin(half), 0.0);
    s.params.q_OB = quaternion_multiply<double>(s.params.q_OB, turn);  // the attitude turned about body y
    cli::ReferenceCheck check;
    const host::reference::ReferenceRun ref = cli::checked_reference(s, {}, check);
    const cli::FirmwareErrors f = cli::firmware_errors<float>(s, ref);
    const cli::FirmwareErrors g = cli::float_floor_errors(s, ref);
    if (f.status != Status::ok || g.status != Status::ok) {
      std::fprintf(stderr, "attsim_bench_float_spread: run %d did not complete\n", k);
      return 1;
    }
    fl.push_back(f.max_angle_error_rad);
    floor.push_back(g.max_angle_error_rad);
    std::printf("%4d %14.3e %14.3e\n", k, fl.back(), floor.back());
  }
  const Summary a = summarise(fl), b = summarise(floor);
  std::printf("median %14.3e %14.3e\nmean   %14.3e %14.3e\nmax    %14.3e %14.3e\n", a.median, b.median, a.mean,
              b.mean, a.max, b.max);
  return 0;
}
