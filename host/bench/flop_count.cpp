// flop_count.cpp — the floating-point operations of one simulator step, counted by running it.
//
// The firmware's own templates are instantiated with the counting scalar of counted_scalar.hpp and
// run on every case of bench_cases.hpp: Simulator::step (RK4, renormalisation, the finiteness check)
// averaged over 100 steps, and one right-hand-side evaluation sys(x, dxdt, t). Counts are exact, not
// estimates: each is what that code path executes. docs/performance.md sets them against a hand count.
// Usage: attsim_bench_flops [OUT.json]   (prints the table; writes it as JSON)
#include <cinttypes>
#include <cstdio>
#include <string>

#include "counted_scalar.hpp"  // before any firmware header: the std overloads must be visible there
#include "bench_cases.hpp"
#include "attsim/sim/simulator.hpp"

namespace {

using attsim::host::bench::Counted;
using attsim::host::bench::counted_ops;
using attsim::host::bench::OpTally;
using attsim::host::bench::TorqueMix;

constexpr std::uint32_t counted_steps = 100;  //!< steps averaged per case

/// Tally per step over `counted_steps` steps, and of one right-hand-side evaluation.
struct CaseCount {
  double step[6] = {};  //!< add, mul, div, neg, sqrt, trig per step
  OpTally rhs;          //!< one evaluation
  double step_flops = 0;  //!< add + mul + div + sqrt per step
};

CaseCount count(TorqueMix mix) {
  attsim::Simulator<Counted> sim;
  CaseCount out;
  if (sim.init(attsim::host::bench::bench_params<Counted>(mix)) != attsim::Status::ok) return out;
  sim.step(8);
  counted_ops = OpTally{};
  sim.step(counted_steps);
  const OpTally s = counted_ops;
  const double n = counted_steps;
  out.step[0] = double(s.add) / n;
  out.step[1] = double(s.mul) / n;
  out.step[2] = double(s.div) / n;
  out.step[3] = double(s.neg) / n;
  out.step[4] = double(s.sqrt) / n;
  out.step[5] = double(s.trig) / n;
  out.step_flops = double(s.flops()) / n;
  attsim::StateVector<Counted> dxdt;
  const Counted t = sim.time();  // outside the tally: the evaluation alone is counted
  counted_ops = OpTally{};
  sim.dynamics()(sim.state(), dxdt, t);
  out.rhs = counted_ops;
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const TorqueMix mixes[] = {TorqueMix::none,  TorqueMix::gg,  TorqueMix::magnet,      TorqueMix::shell,
                             TorqueMix::aero,  TorqueMix::all, TorqueMix::all_inclined};
  std::printf("floating-point operations per simulator step (RK4 + renormalisation + finiteness check)\n");
  std::printf("%-13s %6s %6s %5s %5s %5s %5s %8s | %s\n", "case", "add", "mul", "div", "neg", "sqrt", "trig",
              "flops", "one RHS: add mul div sqrt trig = flops");
  std::string json = "{";
  bool first = true;
  for (TorqueMix mix : mixes) {
    const CaseCount c = count(mix);
    const char* name = attsim::host::bench::mix_name(mix);
    std::printf("%-13s %6.0f %6.0f %5.0f %5.0f %5.0f %5.0f %8.0f | %" PRIu64 " %" PRIu64 " %" PRIu64 " %" PRIu64
                " %" PRIu64 " = %" PRIu64 "\n",
                name, c.step[0], c.step[1], c.step[2], c.step[3], c.step[4], c.step[5], c.step_flops, c.rhs.add,
                c.rhs.mul, c.rhs.div, c.rhs.sqrt, c.rhs.trig, c.rhs.flops());
    char buf[512];
    std::snprintf(buf, sizeof buf,
                  "%s\n \"%s\": {\"step\": {\"add\": %.0f, \"mul\": %.0f, \"div\": %.0f, \"neg\": %.0f, \"sqrt\": %.0f, "
                  "\"trig\": %.0f, \"flops\": %.0f}, \"rhs\": {\"add\": %" PRIu64 ", \"mul\": %" PRIu64
                  ", \"div\": %" PRIu64 ", \"sqrt\": %" PRIu64 ", \"trig\": %" PRIu64 ", \"flops\": %" PRIu64 "}}",
                  first ? "" : ",", name, c.step[0], c.step[1], c.step[2], c.step[3], c.step[4], c.step[5],
                  c.step_flops, c.rhs.add, c.rhs.mul, c.rhs.div, c.rhs.sqrt, c.rhs.trig, c.rhs.flops());
    json += buf;
    first = false;
  }
  json += "\n}\n";
  if (argc > 1) {
    FILE* f = std::fopen(argv[1], "w");
    if (f == nullptr) {
      std::fprintf(stderr, "attsim_bench_flops: cannot write %s\n", argv[1]);
      return 1;
    }
    std::fputs(json.c_str(), f);
    std::fclose(f);
  }
  return 0;
}
