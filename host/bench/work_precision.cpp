// work_precision.cpp — attitude error against the reference vs cost, for dt over two decades.
//
// For the default satellite with all torques (equatorial orbit), over 56 800 s (10 orbits of 5677 s)
// sampled every 100 s: the host reference (host/reference, long double RKF7(8), checked against a run
// at a 100× tighter tolerance), then the firmware simulator in double and in float at dt = 0.1 … 10 s,
// and in float the same right-hand side with the plain state update (plain_update.hpp: the increment
// rounded into the state, q renormalised every step; scalar "float_plain"), the baseline of the
// simulator's compensated update.
// Each row: the maximum attitude error angle over the samples [rad] and the steps taken. The cost of a
// row is its steps times the cost of one step, which bench_report.py takes from the benchmarks (host ns
// per step, target instructions per step). The inclined case is left out: its motion is sensitive to
// initial conditions (the reference's own self-check is only ~1e-8 rad over 10 orbits there).
// Usage: attsim_bench_work_precision [OUT.json]   (prints the table; writes the rows as JSON)
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "attitude_error.hpp"
#include "bench_cases.hpp"
#include "plain_update.hpp"
#include "reference/reference_propagator.hpp"
#include "attsim/sim/simulator.hpp"

namespace {

namespace ref = attsim::host::reference;
using attsim::host::bench::TorqueMix;

constexpr double sample_every = 100.0;           //!< [s] spacing of the error samples
constexpr int samples = 568;                     //!< samples after t = 0 (56 800 s, 10 orbits)
constexpr double steps_dt[] = {0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0};  //!< [s] each divides sample_every

/// One row of the table.
struct Row {
  std::string mix;         //!< torque mix name
  std::string scalar;      //!< "double", "float" or "float_plain"
  double dt = 0;           //!< [s]
  std::uint64_t steps = 0; //!< steps over the run
  double max_angle_error_rad = 0;  //!< [rad] over the samples
  bool ok = true;          //!< every step succeeded
};

/// The firmware in scalar T at step dt against the reference samples; with `plain`, the plain update.
template <typename T> Row run(TorqueMix mix, double dt, const ref::ReferenceRun& reference, bool plain = false) {
  attsim::SimulatorParams<T> p = attsim::host::bench::bench_params<T>(mix);
  p.dt = static_cast<T>(dt);
  Row row;
  row.mix = attsim::host::bench::mix_name(mix);
  row.scalar = sizeof(T) == sizeof(float) ? (plain ? "float_plain" : "float") : "double";
  row.dt = dt;
  attsim::Simulator<T> sim;
  row.ok = sim.init(p) == attsim::Status::ok;
  attsim::host::bench::PlainUpdateRun<T> baseline(sim, p.dt);
  const auto per_sample = static_cast<std::uint32_t>(std::lround(sample_every / dt));
  for (int k = 1; k <= samples && row.ok; ++k) {
    row.ok = plain ? baseline.step(per_sample) : sim.step(per_sample) == attsim::Status::ok;
    row.steps += per_sample;
    const attsim::Vec4<T> q = plain ? baseline.q_OB() : sim.q_OB();
    const attsim::Vec4<ref::Real> q_real = q.template cast<ref::Real>();
    const double angle = double(attsim::cli::attitude_error_angle(q_real, reference.samples[std::size_t(k)].C_OB));
    row.max_angle_error_rad = std::fmax(row.max_angle_error_rad, angle);
  }
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<ref::Real> times;
  for (int k = 0; k <= samples; ++k) times.push_back(ref::Real(k) * ref::Real(sample_every));
  std::vector<Row> rows;
  std::string reference_json;
  std::printf("work-precision: default satellite, all torques, %.0f s (10 orbits), error sampled every %.0f s\n",
              samples * sample_every, sample_every);
  std::printf("%-6s %-7s %7s %9s %14s\n", "case", "scalar", "dt [s]", "steps", "max err [rad]");
  for (TorqueMix mix : {TorqueMix::all}) {
    const attsim::SimulatorParams<double> p = attsim::host::bench::bench_params<double>(mix);
    const ref::ReferenceRun reference = ref::propagate_reference(p, times);
    ref::ReferenceOptions tight;
    tight.tolerance /= 100;
    const ref::ReferenceRun check = ref::propagate_reference(p, times, tight);
    double self_check = 0;
    for (std::size_t k = 0; k < times.size(); ++k)
      self_check = std::fmax(self_check, double(attsim::cli::attitude_error_angle(reference.samples[k].C_OB,
                                                                                    check.samples[k].C_OB)));
    std::printf("%-6s reference self-check (100x tighter tolerance): %.2e rad\n",
                attsim::host::bench::mix_name(mix), self_check);
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s\"%s\": %.6e", reference_json.empty() ? "" : ", ",
                  attsim::host::bench::mix_name(mix), self_check);
    reference_json += buf;
    for (double dt : steps_dt) rows.push_back(run<double>(mix, dt, reference));
    for (double dt : steps_dt) rows.push_back(run<float>(mix, dt, reference));
    for (double dt : steps_dt) rows.push_back(run<float>(mix, dt, reference, true));
  }
  bool ok = true;
  for (const Row& r : rows) {
    std::printf("%-6s %-7s %7.1f %9" PRIu64 " %14.3e%s\n", r.mix.c_str(), r.scalar.c_str(), r.dt, r.steps,
                r.max_angle_error_rad, r.ok ? "" : "  (a step failed)");
    ok = ok && r.ok;
  }
  if (argc > 1) {
    FILE* f = std::fopen(argv[1], "w");
    if (f == nullptr) {
      std::fprintf(stderr, "attsim_bench_work_precision: cannot write %s\n", argv[1]);
      return 1;
    }
    std::fprintf(f, "{\"duration_s\": %.1f, \"sample_every_s\": %.1f, \"reference_self_check_rad\": {%s},\n \"rows\": [",
                 samples * sample_every, sample_every, reference_json.c_str());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const Row& r = rows[i];
      std::fprintf(f,
                   "%s\n  {\"case\": \"%s\", \"scalar\": \"%s\", \"dt_s\": %.3f, \"steps\": %" PRIu64
                   ", \"max_angle_error_rad\": %.6e, \"ok\": %s}",
                   i == 0 ? "" : ",", r.mix.c_str(), r.scalar.c_str(), r.dt, r.steps, r.max_angle_error_rad,
                   r.ok ? "true" : "false");
    }
    std::fprintf(f, "\n]}\n");
    std::fclose(f);
  }
  return ok ? 0 : 1;
}
