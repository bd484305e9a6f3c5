// no_heap_test.cpp — init and 1000 steps allocate nothing, in float and in double, through the C++ and
// the C API. This executable replaces the C allocator (every operator new ends in malloc) with
// counting wrappers around glibc's own, so any allocation anywhere in the process is seen.
#include <cstddef>
#include <cstdint>

#include "attsim/attsim.h"
#include "attsim/attsim_igrf.h"
#include "attsim/sim/simulator.hpp"
#include "default_satellite.hpp"

// glibc's own entry points: their names are the implementation's, which is why this file may declare them.
#if defined(__clang__)
#pragma clang diagnostic push
#pragma clang diagnostic ignored "-Wreserved-identifier"
#endif
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);
}
#if defined(__clang__)
#pragma clang diagnostic pop
#endif

namespace {
std::uint64_t g_allocations = 0;  // allocation calls seen since start
}

extern "C" {
void* malloc(std::size_t n) { ++g_allocations; return __libc_malloc(n); }
void* calloc(std::size_t n, std::size_t s) { ++g_allocations; return __libc_calloc(n, s); }
void* realloc(void* p, std::size_t n) { ++g_allocations; return __libc_realloc(p, n); }
void* memalign(std::size_t a, std::size_t n) { ++g_allocations; return __libc_memalign(a, n); }
void* aligned_alloc(std::size_t a, std::size_t n) { ++g_allocations; return __libc_memalign(a, n); }
int posix_memalign(void** p, std::size_t a, std::size_t n) {
  ++g_allocations;
  *p = __libc_memalign(a, n);
  return *p != nullptr ? 0 : 12;
}
void free(void* p) { __libc_free(p); }
}

#include "CppUTest/TestHarness.h"

namespace {
template <typename T> std::uint64_t allocations_in_init_and_1000_steps() {
  const attsim::SimulatorParams<T> p = attsim::host::default_satellite<T>();
  attsim::Simulator<T> sim;
  const std::uint64_t before = g_allocations;
  const attsim::Status s1 = sim.init(p);
  const attsim::Status s2 = sim.step(1000);
  T e = T(0);
  sim.energy(e);
  const auto tt = sim.torques();
  const std::uint64_t after = g_allocations;
  CHECK(s1 == attsim::Status::ok);
  CHECK(s2 == attsim::Status::ok);
  CHECK(tt.total.norm() > T(0));
  return after - before;
}

/// Allocations made by params_default, init and 1000 steps of a C API configuration (set: the changes to
/// the defaults).
template <typename Storage, typename Params, typename Default, typename Init, typename Step, typename Set>
std::uint64_t c_api_allocations(Default params_default, Init init, Step step, Set set) {
  static Storage sim;
  Params p;
  const std::uint64_t before = g_allocations;
  const attsim_status d = params_default(&p);
  set(p);
  const attsim_status a = init(&sim, &p);
  const attsim_status b = step(&sim, 1000u);
  const std::uint64_t after = g_allocations;
  LONGS_EQUAL(ATTSIM_OK, d);
  LONGS_EQUAL(ATTSIM_OK, a);
  LONGS_EQUAL(ATTSIM_OK, b);
  return after - before;
}
}  // namespace

TEST_GROUP(NoHeap){};

TEST(NoHeap, TheCounterSeesAnAllocation) {
  const std::uint64_t before = g_allocations;
  void* volatile p = malloc(16);
  free(p);
  CHECK(g_allocations == before + 1);
}

TEST(NoHeap, DoubleInitAndThousandStepsAllocateNothing) {
  LONGS_EQUAL(0, static_cast<long>(allocations_in_init_and_1000_steps<double>()));
}

TEST(NoHeap, FloatInitAndThousandStepsAllocateNothing) {
  LONGS_EQUAL(0, static_cast<long>(allocations_in_init_and_1000_steps<float>()));
}

TEST(NoHeap, TheCApiAllocatesNothing) {
  const auto magnet_on = [](attsim_params_f& p) {
    p.magnet_enabled = 1;
    p.magnet_dipole[2] = 0.3f;
  };
  LONGS_EQUAL(0, static_cast<long>(c_api_allocations<attsim_sim_f, attsim_params_f>(
                     attsim_params_default_f, attsim_init_f, attsim_step_f, magnet_on)));
  LONGS_EQUAL(0, static_cast<long>(c_api_allocations<attsim_sim_d, attsim_params_d>(
                     attsim_params_default_d, attsim_init_d, attsim_step_d, [](attsim_params_d&) {})));
}

TEST(NoHeap, TheIgrfSimulatorCApiAllocatesNothing) {
  const auto magnet_on = [](auto& p) { p.standard.magnet_enabled = 1; };
  LONGS_EQUAL(0, static_cast<long>(c_api_allocations<attsim_igrf_sim_f, attsim_igrf_sim_params_f>(
                     attsim_igrf_sim_params_default_f, attsim_igrf_sim_init_f, attsim_igrf_sim_step_f, magnet_on)));
  LONGS_EQUAL(0, static_cast<long>(c_api_allocations<attsim_igrf_sim_d, attsim_igrf_sim_params_d>(
                     attsim_igrf_sim_params_default_d, attsim_igrf_sim_init_d, attsim_igrf_sim_step_d, magnet_on)));
}
