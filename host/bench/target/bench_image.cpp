// bench_image.cpp — the bare-metal benchmark image: intervals of work between marks, for the qemu plugin.
//
// Built for Cortex-M4F in float and Cortex-M7 in double (ATTSIM_BENCH_SCALAR, host/bench/target). For
// every case of host/bench/bench_cases.hpp (standard and passive-magnetic) it initialises a simulator, takes
// a few warm-up steps, then
// brackets `steps` steps of Simulator::step (one call of step(steps)) and `steps` right-hand-side
// evaluations between calls of attsim_bench_mark(). The plugin (insn_count_plugin.c) records the
// instruction counter at each mark; this image prints, over semihosting, what each interval held:
//   "interval <first mark index> <kind> <case> <repetitions>"
// with kind "step" (instructions / repetitions = per RK4 step, renormalisation and checks included),
// "rhs" (per evaluation of sys(x, dxdt, t)), "field" (per IGRF-14 evaluation B_E(r_E), case igrf<N> for
// the degrees N of field_degrees) or "empty"; built with ATTSIM_BENCH_IGRF_STEP, the step and rhs of case
// all_inclined_igrf13 (the all_inclined satellite in IGRF-14 of degree 13) (two marks back to back: the marks' own cost, subtracted by
// bench_report.py). Exit status 0 when every simulator step succeeded.
#include <cstdint>

#include "attsim/field/igrf.hpp"
#include "attsim/field/igrf_field.hpp"
#include "attsim/sim/simulator.hpp"
#include "attsim_baremetal/semihosting.h"
#include "bench_cases.hpp"

#ifndef ATTSIM_BENCH_SCALAR
#error "define ATTSIM_BENCH_SCALAR (float or double)"
#endif

using Scalar = ATTSIM_BENCH_SCALAR;
using attsim::host::bench::PassiveMix;
using attsim::host::bench::TorqueMix;

extern "C" {
/// The marker the plugin hooks: an empty function that is always called, never inlined.
__attribute__((noinline, used)) void attsim_bench_mark(void) { __asm__ volatile("" ::: "memory"); }
}

namespace {

constexpr std::uint32_t warmup_steps = 8;     //!< [-] steps before counting (first-touch effects)
constexpr std::uint32_t counted_steps = 100;  //!< [-] steps per counted interval
unsigned next_mark = 0;                       //!< index of the next mark (the plugin numbers them alike)

void mark() {
  attsim_bench_mark();
  ++next_mark;
}

/// Decimal text of n into buf (at least 11 chars); returns buf.
char* decimal(std::uint32_t n, char* buf) {
  char tmp[11];
  int len = 0;
  do {
    tmp[len++] = static_cast<char>('0' + n % 10u);
    n /= 10u;
  } while (n != 0u);
  for (int i = 0; i < len; ++i) buf[i] = tmp[len - 1 - i];
  buf[len] = '\0';
  return buf;
}

/// Prints "interval <first> <kind> <name> <repetitions>\n".
void report(unsigned first, const char* kind, const char* name, std::uint32_t repetitions) {
  char number[11];
  semihosting_write0("interval ");
  semihosting_write0(decimal(first, number));
  semihosting_write0(" ");
  semihosting_write0(kind);
  semihosting_write0(" ");
  semihosting_write0(name);
  semihosting_write0(" ");
  semihosting_write0(decimal(repetitions, number));
  semihosting_write0("\n");
}

attsim::Simulator<Scalar> sim;  //!< one simulator, re-initialised per case (static storage, as on board)
#ifndef ATTSIM_BENCH_ROD_CAPACITY
#error "ATTSIM_BENCH_ROD_CAPACITY is set by host/bench/target/CMakeLists.txt (default 8, the C API's)"
#endif
/// The same for the passive cases, with a rod capacity of ATTSIM_BENCH_ROD_CAPACITY.
attsim::Simulator<Scalar, attsim::PassiveMagneticModels<Scalar, ATTSIM_BENCH_ROD_CAPACITY>> passive;
#ifdef ATTSIM_BENCH_IGRF_STEP
/// The standard set in the IGRF-14 field of degree 13 (field/igrf_field.hpp), for the case all_inclined_igrf13.
/// In an image of its own (ATTSIM_BENCH_IGRF_STEP): beside the other simulators its code takes GCC's
/// inlining budget of the unit, and the standard cases' right-hand side is then called, not inlined, from
/// the RK4 step (57 more instructions per step), which is not what the standard programs run.
attsim::Simulator<Scalar, attsim::StandardModels<Scalar>, attsim::IgrfField<Scalar, 13>> igrf_sim;
#endif

/// Counts the step and the right-hand side of simulator s (initialised) as case `name`; false when a
/// step failed.
template <typename Sim> bool count_case(Sim& s, const char* name) {
  if (s.step(warmup_steps) != attsim::Status::ok) return false;

  unsigned first = next_mark;
  mark();
  const attsim::Status st = s.step(counted_steps);
  mark();
  report(first, "step", name, counted_steps);

  // The right-hand side alone, at the current state: what one of the four RK stages costs.
  const typename Sim::State x = s.state();
  typename Sim::State dxdt;
  const Scalar t = s.time();
  first = next_mark;
  mark();
  for (std::uint32_t i = 0; i < counted_steps; ++i) {
    s.dynamics()(x, dxdt, t);
    __asm__ volatile("" : : "r"(&dxdt), "r"(&x) : "memory");  // each evaluation is kept and redone
  }
  mark();
  report(first, "rhs", name, counted_steps);
  return st == attsim::Status::ok;
}

bool run_case(TorqueMix mix) {
  if (sim.init(attsim::host::bench::bench_params<Scalar>(mix)) != attsim::Status::ok) return false;
  return count_case(sim, attsim::host::bench::mix_name(mix));
}

bool run_passive_case(PassiveMix mix) {
  using namespace attsim::host::bench;
  if (init_passive(passive, mix) != attsim::Status::ok) return false;
  return count_case(passive, passive_mix_name(mix));
}

/// The all_inclined satellite in IGRF-14 to degree 13 (2026.0, Ω = 1 rad, θ0 = 0.5 rad): the field
/// evaluated at every RK stage.
#ifdef ATTSIM_BENCH_IGRF_STEP
bool run_igrf_case() {
  attsim::IgrfFieldParams<Scalar> f;
  f.epoch = Scalar(2026.0);
  f.raan = Scalar(1.0);
  f.era_at_epoch = Scalar(0.5);
  if (igrf_sim.init(attsim::host::bench::bench_params<Scalar>(TorqueMix::all_inclined), f) != attsim::Status::ok)
    return false;
  return count_case(igrf_sim, "all_inclined_igrf13");
}
#endif

/// Earth-fixed points [m] the field is evaluated at in turn: 500 km up, spread over latitude and longitude.
const attsim::Vec3<Scalar> field_points[8] = {
    {Scalar(6.20e6), Scalar(2.10e6), Scalar(1.30e6)},  {Scalar(-3.10e6), Scalar(4.40e6), Scalar(4.10e6)},
    {Scalar(1.00e5), Scalar(-2.00e5), Scalar(6.87e6)}, {Scalar(-5.90e6), Scalar(-3.20e6), Scalar(-1.00e6)},
    {Scalar(2.40e6), Scalar(-5.00e6), Scalar(-4.00e6)}, {Scalar(6.80e6), Scalar(0.0), Scalar(9.0e5)},
    {Scalar(-1.20e6), Scalar(6.50e6), Scalar(-1.90e6)}, {Scalar(3.30e6), Scalar(3.30e6), Scalar(-5.10e6)}};

/// Counts one evaluation of B_E(r_E) of IGRF-14 at degree N (the model initialised for 2026.0).
template <int N> bool run_field_case(const char* name) {
  static attsim::Igrf<Scalar, N> model;  // static storage, as on board
  if (model.init(Scalar(2026.0)) != attsim::Status::ok) return false;
  const unsigned first = next_mark;
  mark();
  for (std::uint32_t i = 0; i < counted_steps; ++i) {
    const attsim::Vec3<Scalar> b = model.earth_fixed(field_points[i % 8u]);
    __asm__ volatile("" : : "r"(&b) : "memory");  // each evaluation is kept and redone
  }
  mark();
  report(first, "field", name, counted_steps);
  return true;
}

}  // namespace

int main() {
  semihosting_write0(sizeof(Scalar) == 4 ? "attsim bench image: float\n" : "attsim bench image: double\n");
  const unsigned first = next_mark;
  mark();
  mark();
  report(first, "empty", "none", 1);
  bool ok = true;
  for (TorqueMix mix : {TorqueMix::none, TorqueMix::gg, TorqueMix::magnet, TorqueMix::shell, TorqueMix::aero,
                        TorqueMix::all, TorqueMix::all_inclined}) {
    ok = run_case(mix) && ok;
  }
  ok = run_field_case<4>("igrf4") && ok;
  ok = run_field_case<8>("igrf8") && ok;
  ok = run_field_case<13>("igrf13") && ok;
#ifdef ATTSIM_BENCH_IGRF_STEP
  ok = run_igrf_case() && ok;
#endif
  for (PassiveMix mix : attsim::host::bench::passive_mixes) {
    ok = run_passive_case(mix) && ok;
  }
  semihosting_write0(ok ? "attsim bench image: done\n" : "attsim bench image: a step failed\n");
  return ok ? 0 : 1;
}
