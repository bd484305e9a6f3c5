// storage_test.cpp — what the C API takes for an initialised simulator (attsim/attsim.h, "Storage"):
// zeroed storage, the other scalar's storage and a byte copy placed elsewhere are not simulators; the
// bytes of a simulator written back where it was initialised are that simulator; a rejected init keeps
// the previous one. Float and double alike.
#include <cstring>

#include "attsim/attsim.h"
#include "fuzz/c_api_traits.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using attsim::fuzz::CApi;

template <typename Api> void a_copy_elsewhere_is_not_a_simulator() {
  using T = typename Api::T;
  typename Api::Params p;
  LONGS_EQUAL(ATTSIM_OK, Api::params_default(&p));
  static typename Api::Sim original, copy;  // static: zeroed, as a flight program's storage is
  LONGS_EQUAL(ATTSIM_OK, Api::init(&original, &p));
  LONGS_EQUAL(ATTSIM_OK, Api::step(&original, 10));
  std::memcpy(&copy, &original, sizeof copy);
  T q[4];
  LONGS_EQUAL(ATTSIM_NOT_INITIALISED, Api::step(&copy, 1));
  LONGS_EQUAL(ATTSIM_NOT_INITIALISED, Api::quaternion(&copy, q));
  CHECK(std::memcmp(&copy, &original, sizeof copy) == 0);  // refused: nothing written
  LONGS_EQUAL(ATTSIM_OK, Api::step(&original, 1));          // the original is untouched by all this
  // Initialised in its own right, the copy is a simulator.
  LONGS_EQUAL(ATTSIM_OK, Api::init(&copy, &p));
  LONGS_EQUAL(ATTSIM_OK, Api::step(&copy, 11));
  T qa[4], qb[4];
  LONGS_EQUAL(ATTSIM_OK, Api::quaternion(&original, qa));
  LONGS_EQUAL(ATTSIM_OK, Api::quaternion(&copy, qb));
  CHECK(std::memcmp(qa, qb, sizeof qa) == 0);
}

template <typename Api> void a_checkpoint_written_back_resumes_the_same_run() {
  using T = typename Api::T;
  typename Api::Params p;
  LONGS_EQUAL(ATTSIM_OK, Api::params_default(&p));
  p.magnet_enabled = 1;
  p.magnet_dipole[2] = T(0.05);
  p.omega_BN_B[0] = T(2e-3);
  static typename Api::Sim sim;
  LONGS_EQUAL(ATTSIM_OK, Api::init(&sim, &p));
  LONGS_EQUAL(ATTSIM_OK, Api::step(&sim, 100));
  static typename Api::Sim saved;
  std::memcpy(&saved, &sim, sizeof saved);
  LONGS_EQUAL(ATTSIM_OK, Api::step(&sim, 500));
  T first[4], again[4], t_first, t_again;
  LONGS_EQUAL(ATTSIM_OK, Api::quaternion(&sim, first));
  LONGS_EQUAL(ATTSIM_OK, Api::time(&sim, &t_first));
  std::memcpy(&sim, &saved, sizeof sim);
  LONGS_EQUAL(ATTSIM_OK, Api::step(&sim, 500));
  LONGS_EQUAL(ATTSIM_OK, Api::quaternion(&sim, again));
  LONGS_EQUAL(ATTSIM_OK, Api::time(&sim, &t_again));
  CHECK(std::memcmp(first, again, sizeof first) == 0);
  CHECK(t_first == t_again);
}

}  // namespace

TEST_GROUP(CApiStorage){};

TEST(CApiStorage, AByteCopyPlacedElsewhereIsNotASimulatorFloat) { a_copy_elsewhere_is_not_a_simulator<CApi<float>>(); }
TEST(CApiStorage, AByteCopyPlacedElsewhereIsNotASimulatorDouble) { a_copy_elsewhere_is_not_a_simulator<CApi<double>>(); }

TEST(CApiStorage, ACheckpointWrittenBackResumesTheSameRunFloat) {
  a_checkpoint_written_back_resumes_the_same_run<CApi<float>>();
}
TEST(CApiStorage, ACheckpointWrittenBackResumesTheSameRunDouble) {
  a_checkpoint_written_back_resumes_the_same_run<CApi<double>>();
}

// Storage of one scalar handed to the other's functions (through a cast) is not taken for a simulator.
TEST(CApiStorage, TheOtherScalarsSimulatorIsNotASimulator) {
  attsim_params_d pd;
  attsim_params_default_d(&pd);
  static attsim_sim_d sim_d;  // the larger of the two, so reading it as float storage stays inside it
  LONGS_EQUAL(ATTSIM_OK, attsim_init_d(&sim_d, &pd));
  float t = 0.0f;
  LONGS_EQUAL(ATTSIM_NOT_INITIALISED, attsim_get_time_f(reinterpret_cast<const attsim_sim_f*>(&sim_d), &t));
  LONGS_EQUAL(ATTSIM_NOT_INITIALISED, attsim_step_f(reinterpret_cast<attsim_sim_f*>(&sim_d), 1));
  double td = -1.0;
  LONGS_EQUAL(ATTSIM_OK, attsim_get_time_d(&sim_d, &td));
  DOUBLES_EQUAL(0.0, td, 0.0);
}

// A rejected init after a successful one is not a reset: the simulator keeps its state and parameters.
TEST(CApiStorage, ARejectedInitKeepsTheSimulatorThatWasThere) {
  attsim_params_f p;
  attsim_params_default_f(&p);
  static attsim_sim_f sim;
  LONGS_EQUAL(ATTSIM_OK, attsim_init_f(&sim, &p));
  LONGS_EQUAL(ATTSIM_OK, attsim_step_f(&sim, 7));
  static attsim_sim_f before;
  std::memcpy(&before, &sim, sizeof before);
  attsim_params_f bad = p;
  bad.dt = -1.0f;
  LONGS_EQUAL(ATTSIM_INVALID_TIME_STEP, attsim_init_f(&sim, &bad));
  CHECK(std::memcmp(&before, &sim, sizeof sim) == 0);
  LONGS_EQUAL(ATTSIM_OK, attsim_step_f(&sim, 1));
  float t = 0.0f;
  LONGS_EQUAL(ATTSIM_OK, attsim_get_time_f(&sim, &t));
  DOUBLES_EQUAL(0.8, t, 1e-6);
}
