// step_benchmarks.cpp — ns per RK4 step on the host: attsim, Boost.Odeint and the plain implementation.
//
// Benchmarks are named <implementation>/<scalar>/<mix> (e.g. attsim/double/all); one iteration is one
// RK4 step of the case's dt with the quaternion renormalised, so Google Benchmark's time per iteration
// is the time per step [ns]. Before timing, the three implementations are run side by side for
// `agreement_steps` steps and must agree (the comparison is only fair if they compute the same thing);
// the program exits non-zero otherwise. rhs-independent/rhs-chained time one right-hand-side evaluation
// (throughput and latency: see those functions). A scalar-throughput probe (scalar/flops) gives the machine's
// rate of independent scalar multiply-adds, the denominator of the flop floor (docs/performance.md).
// field/<scalar>/igrf<N> times one IGRF-14 evaluation B_E(r_E) at degree N (docs/field.md), at points
// taken in turn from a fixed set; attsim/<scalar>/all_inclined_igrf13 one step in IGRF-14 of degree 13;
// attsim/<scalar>/rods4… one step of the passive-magnetic cases (four hysteresis rods; bench_cases.hpp).
// Run by host/bench/bench_report.py (make bench) with repetitions; any Google Benchmark flag works.
#include <cmath>
#include <cstdio>
#include <string>

#include <benchmark/benchmark.h>

#include "bench_cases.hpp"
#include "odeint_runner.hpp"
#include "plain_model.hpp"
#include "attsim/field/igrf.hpp"
#include "attsim/field/igrf_field.hpp"
#include "attsim/sim/model_sets.hpp"
#include "attsim/sim/simulator.hpp"

namespace {

using attsim::host::bench::TorqueMix;

constexpr int agreement_steps = 2000;  //!< steps of the side-by-side check (200 s of the default)

/// attsim's simulator as the benchmarks drive it.
template <typename T> struct AttsimRunner {
  attsim::Simulator<T> sim;
  explicit AttsimRunner(const attsim::SimulatorParams<T>& p) { sim.init(p); }
  void step() { sim.step(1); }
  const attsim::StateVector<T>& state() const { return sim.state(); }
};

template <typename T> attsim::Simulator<T> initialised(const attsim::SimulatorParams<T>& p) {
  attsim::Simulator<T> sim;
  sim.init(p);
  return sim;
}

/// One step per iteration of implementation R on the case `mix`, scalar T.
template <typename T, typename Runner> void run_steps(benchmark::State& state, Runner runner) {
  for (auto _ : state) {
    runner.step();
    benchmark::DoNotOptimize(runner.state());
  }
  state.SetItemsProcessed(state.iterations());
}

template <typename T> void attsim_case(benchmark::State& state, TorqueMix mix) {
  run_steps<T>(state, AttsimRunner<T>(attsim::host::bench::bench_params<T>(mix)));
}

template <typename T> void odeint_case(benchmark::State& state, TorqueMix mix) {
  const attsim::SimulatorParams<T> p = attsim::host::bench::bench_params<T>(mix);
  const attsim::Simulator<T> sim = initialised(p);
  run_steps<T>(state, attsim::host::bench::OdeintRunner<T>(sim, p.dt));
}

template <typename T> void plain_case(benchmark::State& state, TorqueMix mix) {
  run_steps<T>(state, attsim::host::bench::PlainModel<T>(attsim::host::bench::bench_params<T>(mix)));
}

// An asm operand that keeps a double in a floating-point register.
#if defined(__x86_64__) || defined(__i386__)
#define ATTSIM_FP_REGISTER(x) "+x"(x)
#elif defined(__aarch64__)
#define ATTSIM_FP_REGISTER(x) "+w"(x)
#else
#define ATTSIM_FP_REGISTER(x) "+g"(x)
#endif

/// Machine probe: 12 independent chains of v = v * a + b (one multiply, one add each) in double, each
/// held in its own register by an empty asm, so the compiler can neither vectorise nor fuse them.
void scalar_flops(benchmark::State& state) {
  constexpr int chains = 12;
  constexpr int rounds = 256;
  double v[chains];
  for (int i = 0; i < chains; ++i) v[i] = 1.0 + i;
  double a = 0.999999, b = 1e-7;
  for (auto _ : state) {
    double v0 = v[0], v1 = v[1], v2 = v[2], v3 = v[3], v4 = v[4], v5 = v[5];
    double v6 = v[6], v7 = v[7], v8 = v[8], v9 = v[9], v10 = v[10], v11 = v[11];
    for (int r = 0; r < rounds; ++r) {
#define ATTSIM_CHAIN(x) x = x * a + b; __asm__ volatile("" : ATTSIM_FP_REGISTER(x))
      ATTSIM_CHAIN(v0); ATTSIM_CHAIN(v1); ATTSIM_CHAIN(v2); ATTSIM_CHAIN(v3); ATTSIM_CHAIN(v4);
      ATTSIM_CHAIN(v5); ATTSIM_CHAIN(v6); ATTSIM_CHAIN(v7); ATTSIM_CHAIN(v8); ATTSIM_CHAIN(v9);
      ATTSIM_CHAIN(v10); ATTSIM_CHAIN(v11);
#undef ATTSIM_CHAIN
      __asm__ volatile("" : ATTSIM_FP_REGISTER(a), ATTSIM_FP_REGISTER(b));
    }
    v[0] = v0; v[1] = v1; v[2] = v2; v[3] = v3; v[4] = v4; v[5] = v5;
    v[6] = v6; v[7] = v7; v[8] = v8; v[9] = v9; v[10] = v10; v[11] = v11;
    benchmark::DoNotOptimize(v);
  }
  // 2 flops per chain per round: Google Benchmark's items/s is then flops/s.
  state.SetItemsProcessed(state.iterations() * rounds * chains * 2);
}

/// Largest |difference| between two state vectors.
template <typename A, typename B> double max_diff(const A& a, const B& b) {
  double m = 0;
  for (int i = 0; i < 7; ++i) m = std::fmax(m, std::fabs(double(a(i)) - double(b(i))));
  return m;
}

/// The three implementations agree on `mix` in scalar T within tol; prints the differences.
template <typename T> bool agree(TorqueMix mix, double tol) {
  const attsim::SimulatorParams<T> p = attsim::host::bench::bench_params<T>(mix);
  AttsimRunner<T> a(p);
  attsim::host::bench::OdeintRunner<T> o(a.sim, p.dt);
  attsim::host::bench::PlainModel<T> q(p);
  for (int i = 0; i < agreement_steps; ++i) {
    a.step();
    o.step();
    q.step();
  }
  const double d_odeint = max_diff(a.state(), o.state());
  const double d_plain = max_diff(a.state(), q.state());
  const bool ok = d_odeint <= tol && d_plain <= tol && a.sim.faulted() == false;
  std::printf("agreement after %d steps, %s/%s: |attsim - odeint| = %.2e, |attsim - plain| = %.2e (tol %.0e) %s\n",
              agreement_steps, sizeof(T) == 4 ? "float" : "double", attsim::host::bench::mix_name(mix), d_odeint,
              d_plain, tol, ok ? "ok" : "FAILED");
  return ok;
}

/// One right-hand-side evaluation per iteration at a fixed state: evaluations independent of each other,
/// so the core may overlap them (the throughput of sys(x, dxdt, t)).
template <typename T> void rhs_independent(benchmark::State& state, TorqueMix mix) {
  AttsimRunner<T> a(attsim::host::bench::bench_params<T>(mix));
  const attsim::StateVector<T> x = a.state();
  attsim::StateVector<T> dxdt;
  for (auto _ : state) {
    a.sim.dynamics()(x, dxdt, T(1));
    benchmark::DoNotOptimize(dxdt);
  }
}

/// One evaluation per iteration whose input depends on the previous output, as the RK4 stages do
/// (the latency of sys(x, dxdt, t)); the state moves by 1e-9 of the derivative, so it stays put.
template <typename T> void rhs_chained(benchmark::State& state, TorqueMix mix) {
  AttsimRunner<T> a(attsim::host::bench::bench_params<T>(mix));
  const attsim::StateVector<T> x0 = a.state();
  attsim::StateVector<T> x = x0, dxdt;
  for (auto _ : state) {
    a.sim.dynamics()(x, dxdt, T(1));
    x = x0 + T(1e-9) * dxdt;
  }
  benchmark::DoNotOptimize(x);
}

/// One IGRF-14 evaluation per iteration at degree N (epoch 2026.0), 500 km up, cycling over 8 points.
template <typename T, int N> void igrf_field(benchmark::State& state) {
  attsim::Igrf<T, N> model;
  model.init(T(2026.0));
  attsim::Vec3<T> points[8];
  for (int i = 0; i < 8; ++i) {
    const T lat = T(0.4) * T(i - 4), lon = T(0.8) * T(i);
    points[i] = T(6.878e6) * attsim::Vec3<T>(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat));
  }
  unsigned i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.earth_fixed(points[i++ & 7u]));
  }
  state.SetItemsProcessed(state.iterations());
}

/// One RK4 step per iteration of the all_inclined satellite in IGRF-14 of degree 13 (epoch 2026.0,
/// RAAN 1 rad, Earth rotation angle 0.5 rad at the epoch): the target images' case all_inclined_igrf13.
template <typename T> void attsim_igrf_case(benchmark::State& state) {
  attsim::Simulator<T, attsim::StandardModels<T>, attsim::IgrfField<T, 13>> sim;
  attsim::IgrfFieldParams<T> f;
  f.epoch = T(2026.0);
  f.raan = T(1.0);
  f.era_at_epoch = T(0.5);
  if (sim.init(attsim::host::bench::bench_params<T>(TorqueMix::all_inclined), f) != attsim::Status::ok) {
    state.SkipWithError("IGRF simulator refused its parameters");
    return;
  }
  for (auto _ : state) {
    sim.step(1);
    benchmark::DoNotOptimize(sim.state());
  }
  state.SetItemsProcessed(state.iterations());
}

/// One RK4 step per iteration of a passive-magnetic case (four hysteresis rods, PassiveMagneticModels with
/// the C API's rod capacity of 8): the target images' cases of the same names.
template <typename T> void attsim_passive_case(benchmark::State& state, attsim::host::bench::PassiveMix mix) {
  attsim::Simulator<T, attsim::PassiveMagneticModels<T, 8>> sim;
  if (attsim::host::bench::init_passive(sim, mix) != attsim::Status::ok) {
    state.SkipWithError("passive simulator refused its parameters");
    return;
  }
  for (auto _ : state) {
    sim.step(1);
    benchmark::DoNotOptimize(sim.state());
  }
  if (sim.faulted()) state.SkipWithError("a passive step failed");
  state.SetItemsProcessed(state.iterations());
}

template <typename T> void register_all(const char* scalar) {
  for (TorqueMix mix : {TorqueMix::gg, TorqueMix::all, TorqueMix::all_inclined}) {
    const std::string suffix = std::string("/") + scalar + "/" + attsim::host::bench::mix_name(mix);
    benchmark::RegisterBenchmark(("attsim" + suffix).c_str(), attsim_case<T>, mix);
    benchmark::RegisterBenchmark(("odeint" + suffix).c_str(), odeint_case<T>, mix);
    benchmark::RegisterBenchmark(("plain" + suffix).c_str(), plain_case<T>, mix);
  }
  const std::string all = std::string("/") + scalar + "/all";
  benchmark::RegisterBenchmark(("rhs-independent" + all).c_str(), rhs_independent<T>, TorqueMix::all);
  benchmark::RegisterBenchmark(("rhs-chained" + all).c_str(), rhs_chained<T>, TorqueMix::all);
  const std::string field = std::string("field/") + scalar + "/igrf";
  benchmark::RegisterBenchmark((field + "4").c_str(), igrf_field<T, 4>);
  benchmark::RegisterBenchmark((field + "8").c_str(), igrf_field<T, 8>);
  benchmark::RegisterBenchmark((field + "13").c_str(), igrf_field<T, 13>);
  benchmark::RegisterBenchmark((std::string("attsim/") + scalar + "/all_inclined_igrf13").c_str(), attsim_igrf_case<T>);
  for (attsim::host::bench::PassiveMix mix : attsim::host::bench::passive_mixes) {
    const std::string name = std::string("attsim/") + scalar + "/" + attsim::host::bench::passive_mix_name(mix);
    benchmark::RegisterBenchmark(name.c_str(), attsim_passive_case<T>, mix);
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool ok = true;
  for (TorqueMix mix : {TorqueMix::gg, TorqueMix::all, TorqueMix::all_inclined}) {
    ok = agree<double>(mix, 1e-12) && ok;
    ok = agree<float>(mix, 1e-4) && ok;
  }
  if (!ok) {
    std::fprintf(stderr, "attsim_bench_step: the implementations disagree; not timing them\n");
    return 1;
  }
  std::fflush(stdout);
  register_all<double>("double");
  register_all<float>("float");
  benchmark::RegisterBenchmark("scalar/flops", scalar_flops);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
