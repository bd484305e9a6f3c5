// float_gain.cpp — what the compensated state update gains in float, scenario by scenario.
//
// For each scenario (files given on the command line; the built-in default without any), against the
// checked reference of host/cli/comparison.hpp, at the scenario's report times: the maximum attitude
// error angle of the firmware in double, in float with the plain update (plain_update.hpp: increment
// rounded into the state, q renormalised every step), in float as the simulator runs it (compensated),
// the float floor (float right-hand side, long double state and update), and the double simulator
// given the parameters rounded to float (the step included): what representing the satellite
// in float costs by itself, which no float arithmetic can remove. The gain is plain / compensated.
// Usage: attsim_bench_float_gain [SCENARIO.toml ...]
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/attitude_error.hpp"
#include "cli/comparison.hpp"
#include "plain_update.hpp"
#include "scenario/params_cast.hpp"
#include "scenario/scenario_loader.hpp"

namespace {

using namespace attsim;

/// Max attitude error [rad] of the plain float update over the reports of s against ref.
double plain_float_error(const host::Scenario& s, const host::reference::ReferenceRun& ref) {
  Simulator<float> sim;
  if (sim.init(host::params_cast<float>(s.params)) != Status::ok) return NAN;
  host::bench::PlainUpdateRun<float> run(sim, static_cast<float>(s.params.dt));
  const auto per = static_cast<std::uint32_t>(host::steps_per_output(s));
  double worst = 0;
  for (std::size_t k = 0; k < ref.samples.size(); ++k) {
    if (k > 0 && !run.step(per)) return NAN;
    const Vec4<long double> q = run.q_OB().cast<long double>();
    worst = std::fmax(worst, static_cast<double>(cli::attitude_error_angle(q, ref.samples[k].C_OB)));
  }
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<host::Scenario> scenarios;
  if (argc < 2) scenarios.push_back(host::default_scenario());
  for (int i = 1; i < argc; ++i) {
    host::LoadResult r = host::load_scenario_file(argv[i]);
    if (!r.scenario) {
      std::fprintf(stderr, "attsim_bench_float_gain: %s: cannot load\n", argv[i]);
      return 1;
    }
    scenarios.push_back(*r.scenario);
  }
  std::printf("%-48s %10s %12s %12s %12s %12s %8s\n", "scenario", "double", "float plain", "float", "float floor",
              "float params", "gain");
  for (const host::Scenario& s : scenarios) {
    cli::ReferenceCheck check;
    const host::reference::ReferenceRun ref = cli::checked_reference(s, {}, check);
    const double d = cli::firmware_errors<double>(s, ref).max_angle_error_rad;
    const double fp = plain_float_error(s, ref);
    const double f = cli::firmware_errors<float>(s, ref).max_angle_error_rad;
    const double floor = cli::float_floor_errors(s, ref).max_angle_error_rad;
    host::Scenario rounded = s;
    rounded.params = host::params_cast<double>(host::params_cast<float>(s.params));
    const double params = cli::firmware_errors<double>(rounded, ref).max_angle_error_rad;
    std::printf("%-48s %10.2e %12.2e %12.2e %12.2e %12.2e %8.1f\n", s.source.c_str(), d, fp, f, floor, params,
                fp / f);
  }
  return 0;
}
