// faults_test.cpp — every misuse of the C API, table-driven, and the overflow faults fuzzing found.
//
// Each row names a call, the storage it is made on and the status it must return. For every row the
// storage bytes and the caller's output buffer are compared before and after the call: a refused call
// changes nothing. Storages: never initialised (zeroed, or filled with garbage, or after a rejected
// init), ready (initialised and stepped), faulted (after a step that would have overflowed). Float and
// double run the same table. The overflow cases at the end assert the contract, not the mechanism:
// a value that is not representable in T is never returned with ATTSIM_OK.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "attsim/attsim.h"
#include "fuzz/c_api_traits.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using attsim::fuzz::CApi;

constexpr std::uint32_t kMaxSteps = 1u << 24;  // the documented per-call limit

enum class On { zeroed, garbage, rejected, ready, faulted, none };  // the storage a row uses

/// Everything a row may touch: the storages, valid and invalid parameters, output buffers.
template <typename Api> struct World {
  using T = typename Api::T;
  typename Api::Sim zeroed, garbage, rejected, ready, faulted;  //!< one storage per state
  typename Api::Params good;                                   //!< the defaults
  typename Api::Params bad;                                    //!< negative inertia
  T out[4];                                                    //!< output buffer for vectors
  typename Api::Torques torques;                               //!< output buffer for torques

  World() {
    std::memset(&zeroed, 0, sizeof zeroed);
    std::memset(&garbage, 0xA5, sizeof garbage);
    std::memset(&rejected, 0, sizeof rejected);
    LONGS_EQUAL(ATTSIM_OK, Api::params_default(&good));
    bad = good;
    bad.inertia[1] = T(-1);
    LONGS_EQUAL(ATTSIM_NON_POSITIVE_INERTIA, Api::init(&rejected, &bad));
    LONGS_EQUAL(ATTSIM_OK, Api::init(&ready, &good));
    LONGS_EQUAL(ATTSIM_OK, Api::step(&ready, 10));
    typename Api::Params wild = good;
    wild.omega_BN_B[0] = std::numeric_limits<T>::max() / T(4);  // finite, but ω × Jω overflows
    LONGS_EQUAL(ATTSIM_OK, Api::init(&faulted, &wild));
    LONGS_EQUAL(ATTSIM_NON_FINITE_STATE, Api::step(&faulted, 1));
    std::memset(out, 0x5A, sizeof out);
    std::memset(&torques, 0x5A, sizeof torques);
  }

  typename Api::Sim* sim(On on) {
    switch (on) {
      case On::zeroed: return &zeroed;
      case On::garbage: return &garbage;
      case On::rejected: return &rejected;
      case On::ready: return &ready;
      case On::faulted: return &faulted;
      default: return nullptr;
    }
  }
};

template <typename Api> struct Row {
  const char* what;                                          //!< the misuse, for the failure message
  On on;                                                     //!< the storage it is made on
  attsim_status expected;                                    //!< the status it must return
  attsim_status (*call)(World<Api>&, typename Api::Sim*);    //!< the call
};

template <typename Api> void run_table() {
  using T = typename Api::T;
  using W = World<Api>;
  using S = typename Api::Sim;
  const Row<Api> rows[] = {
      // Null pointers.
      {"params_default(NULL)", On::none, ATTSIM_NULL_ARGUMENT, [](W&, S*) { return Api::params_default(nullptr); }},
      {"init(NULL, p)", On::none, ATTSIM_NULL_ARGUMENT, [](W& w, S*) { return Api::init(nullptr, &w.good); }},
      {"init(NULL, NULL)", On::none, ATTSIM_NULL_ARGUMENT, [](W&, S*) { return Api::init(nullptr, nullptr); }},
      {"init(ready, NULL)", On::ready, ATTSIM_NULL_ARGUMENT, [](W&, S* s) { return Api::init(s, nullptr); }},
      {"init(zeroed, NULL)", On::zeroed, ATTSIM_NULL_ARGUMENT, [](W&, S* s) { return Api::init(s, nullptr); }},
      {"step(NULL, 1)", On::none, ATTSIM_NULL_ARGUMENT, [](W&, S*) { return Api::step(nullptr, 1); }},
      {"step(NULL, absurd)", On::none, ATTSIM_NULL_ARGUMENT, [](W&, S*) { return Api::step(nullptr, 0xFFFFFFFFu); }},
      {"get_quaternion(NULL, q)", On::none, ATTSIM_NULL_ARGUMENT, [](W& w, S*) { return Api::quaternion(nullptr, w.out); }},
      {"get_rate(NULL, w)", On::none, ATTSIM_NULL_ARGUMENT, [](W& w, S*) { return Api::rate(nullptr, w.out); }},
      {"get_angles(NULL, a)", On::none, ATTSIM_NULL_ARGUMENT, [](W& w, S*) { return Api::angles(nullptr, w.out); }},
      {"get_time(NULL, t)", On::none, ATTSIM_NULL_ARGUMENT, [](W& w, S*) { return Api::time(nullptr, w.out); }},
      {"get_energy(NULL, e)", On::none, ATTSIM_NULL_ARGUMENT, [](W& w, S*) { return Api::energy(nullptr, w.out); }},
      {"get_torques(NULL, t)", On::none, ATTSIM_NULL_ARGUMENT, [](W& w, S*) { return Api::torques(nullptr, &w.torques); }},
      {"get_quaternion(ready, NULL)", On::ready, ATTSIM_NULL_ARGUMENT, [](W&, S* s) { return Api::quaternion(s, nullptr); }},
      {"get_rate(ready, NULL)", On::ready, ATTSIM_NULL_ARGUMENT, [](W&, S* s) { return Api::rate(s, nullptr); }},
      {"get_angles(ready, NULL)", On::ready, ATTSIM_NULL_ARGUMENT, [](W&, S* s) { return Api::angles(s, nullptr); }},
      {"get_time(ready, NULL)", On::ready, ATTSIM_NULL_ARGUMENT, [](W&, S* s) { return Api::time(s, nullptr); }},
      {"get_energy(ready, NULL)", On::ready, ATTSIM_NULL_ARGUMENT, [](W&, S* s) { return Api::energy(s, nullptr); }},
      {"get_torques(ready, NULL)", On::ready, ATTSIM_NULL_ARGUMENT, [](W&, S* s) { return Api::torques(s, nullptr); }},
      {"get_torques(faulted, NULL)", On::faulted, ATTSIM_NULL_ARGUMENT, [](W&, S* s) { return Api::torques(s, nullptr); }},

      // Never (successfully) initialised: zeroed, garbage, or after a rejected init.
      {"step(zeroed, 1)", On::zeroed, ATTSIM_NOT_INITIALISED, [](W&, S* s) { return Api::step(s, 1); }},
      {"step(zeroed, 0)", On::zeroed, ATTSIM_NOT_INITIALISED, [](W&, S* s) { return Api::step(s, 0); }},
      {"step(zeroed, absurd)", On::zeroed, ATTSIM_NOT_INITIALISED, [](W&, S* s) { return Api::step(s, 0xFFFFFFFFu); }},
      {"step(garbage, 1)", On::garbage, ATTSIM_NOT_INITIALISED, [](W&, S* s) { return Api::step(s, 1); }},
      {"step(rejected, 1)", On::rejected, ATTSIM_NOT_INITIALISED, [](W&, S* s) { return Api::step(s, 1); }},
      {"get_quaternion(zeroed)", On::zeroed, ATTSIM_NOT_INITIALISED, [](W& w, S* s) { return Api::quaternion(s, w.out); }},
      {"get_rate(garbage)", On::garbage, ATTSIM_NOT_INITIALISED, [](W& w, S* s) { return Api::rate(s, w.out); }},
      {"get_angles(rejected)", On::rejected, ATTSIM_NOT_INITIALISED, [](W& w, S* s) { return Api::angles(s, w.out); }},
      {"get_time(zeroed)", On::zeroed, ATTSIM_NOT_INITIALISED, [](W& w, S* s) { return Api::time(s, w.out); }},
      {"get_energy(garbage)", On::garbage, ATTSIM_NOT_INITIALISED, [](W& w, S* s) { return Api::energy(s, w.out); }},
      {"get_torques(rejected)", On::rejected, ATTSIM_NOT_INITIALISED, [](W& w, S* s) { return Api::torques(s, &w.torques); }},
      {"get_quaternion(zeroed, NULL)", On::zeroed, ATTSIM_NOT_INITIALISED, [](W&, S* s) { return Api::quaternion(s, nullptr); }},
      {"init(garbage, bad)", On::garbage, ATTSIM_NON_POSITIVE_INERTIA, [](W& w, S* s) { return Api::init(s, &w.bad); }},

      // Step after an error: refused until init, whatever n.
      {"step(faulted, 1)", On::faulted, ATTSIM_SIMULATOR_FAULTED, [](W&, S* s) { return Api::step(s, 1); }},
      {"step(faulted, 0)", On::faulted, ATTSIM_SIMULATOR_FAULTED, [](W&, S* s) { return Api::step(s, 0); }},
      {"step(faulted, absurd)", On::faulted, ATTSIM_SIMULATOR_FAULTED, [](W&, S* s) { return Api::step(s, 0xFFFFFFFFu); }},
      {"init(faulted, bad)", On::faulted, ATTSIM_NON_POSITIVE_INERTIA, [](W& w, S* s) { return Api::init(s, &w.bad); }},

      // Absurd step counts.
      {"step(ready, limit + 1)", On::ready, ATTSIM_STEP_COUNT_TOO_LARGE, [](W&, S* s) { return Api::step(s, kMaxSteps + 1u); }},
      {"step(ready, 2^31)", On::ready, ATTSIM_STEP_COUNT_TOO_LARGE, [](W&, S* s) { return Api::step(s, 0x80000000u); }},
      {"step(ready, 2^32 - 1)", On::ready, ATTSIM_STEP_COUNT_TOO_LARGE, [](W&, S* s) { return Api::step(s, 0xFFFFFFFFu); }},
      {"step(ready, 0)", On::ready, ATTSIM_OK, [](W&, S* s) { return Api::step(s, 0); }},

      // Bad parameters on a running simulator: refused, the simulator keeps running as it was.
      {"init(ready, bad)", On::ready, ATTSIM_NON_POSITIVE_INERTIA, [](W& w, S* s) { return Api::init(s, &w.bad); }},
  };

  W world;
  for (const Row<Api>& row : rows) {
    S* s = world.sim(row.on);
    S before_sim;
    if (s != nullptr) std::memcpy(&before_sim, s, sizeof before_sim);
    T before_out[4];
    std::memcpy(before_out, world.out, sizeof before_out);
    typename Api::Torques before_torques = world.torques;

    const attsim_status got = row.call(world, s);

    SimpleString what = StringFromFormat("%s [%s]: %s", row.what, Api::name, attsim_status_name(got));
    LONGS_EQUAL_TEXT(row.expected, got, what.asCharString());
    if (s != nullptr) CHECK_TEXT(std::memcmp(&before_sim, s, sizeof before_sim) == 0, what.asCharString());
    CHECK_TEXT(std::memcmp(before_out, world.out, sizeof before_out) == 0, what.asCharString());
    CHECK_TEXT(std::memcmp(&before_torques, &world.torques, sizeof before_torques) == 0, what.asCharString());
  }

  // After all of that, the ready simulator still steps, and the faulted one reads back its last state.
  LONGS_EQUAL(ATTSIM_OK, Api::step(&world.ready, 5));
  T t = T(0);
  LONGS_EQUAL(ATTSIM_OK, Api::time(&world.ready, &t));
  DOUBLES_EQUAL(1.5, static_cast<double>(t), 1e-6);  // 15 steps of the default 0.1 s
  T w[3];
  LONGS_EQUAL(ATTSIM_OK, Api::rate(&world.faulted, w));
  CHECK(w[0] == std::numeric_limits<T>::max() / T(4));
  LONGS_EQUAL(ATTSIM_OK, Api::init(&world.faulted, &world.good));
  LONGS_EQUAL(ATTSIM_OK, Api::step(&world.faulted, 1));
}

/// |p(iφ)| for RK4's stability polynomial p(z) = 1 + z + z²/2 + z³/6 + z⁴/24, in long double (which is
/// double on armhf: hypot keeps |p| finite where re² would overflow).
long double rk4_gain(long double phi) {
  const long double re = 1 - phi * phi / 2 + phi * phi * phi * phi / 24;
  const long double im = phi - phi * phi * phi / 6;
  return std::hypot(re, im);
}

/// A torque-free symmetric top spinning about its axis at rate w [rad/s]: ω stays constant, and one RK4
/// step multiplies |q| by rk4_gain(w dt / 2) exactly (the kinematics are linear with eigenvalues ±iw/2).
template <typename Api> typename Api::Params spinning_top(typename Api::T w) {
  using T = typename Api::T;
  typename Api::Params p;
  Api::params_default(&p);
  p.gravity_gradient_enabled = 0;
  p.inertia[0] = p.inertia[1] = T(0.03);
  p.inertia[2] = T(0.01);
  p.omega_BN_B[0] = p.omega_BN_B[1] = T(0);
  p.omega_BN_B[2] = w;
  p.dt = T(0.1);
  return p;
}

template <typename Api> void check_quaternion_norm_overflow(typename Api::T w) {
  using T = typename Api::T;
  // The unnormalised quaternion's squared norm exceeds T's range: a plain q / |q| gives zero.
  const long double gain = rk4_gain(static_cast<long double>(w) * 0.1L / 2);
  CHECK(gain * gain > static_cast<long double>(std::numeric_limits<T>::max()));
  CHECK(gain < static_cast<long double>(std::numeric_limits<T>::max()));
  const typename Api::Params p = spinning_top<Api>(w);
  typename Api::Sim sim;
  LONGS_EQUAL(ATTSIM_OK, Api::init(&sim, &p));
  T q0[4], q1[4];
  Api::quaternion(&sim, q0);
  const attsim_status s = Api::step(&sim, 1);
  Api::quaternion(&sim, q1);
  if (s == ATTSIM_OK) {  // accepting is allowed only with a unit quaternion
    long double n2 = 0;
    for (int i = 0; i < 4; ++i) n2 += static_cast<long double>(q1[i]) * static_cast<long double>(q1[i]);
    DOUBLES_EQUAL(1.0, static_cast<double>(std::sqrt(n2)), 1e-5);
  } else {
    LONGS_EQUAL(ATTSIM_NON_FINITE_STATE, s);
    CHECK(std::memcmp(q0, q1, sizeof q0) == 0);
  }
}

template <typename Api> void check_field_scale_overflow() {
  using T = typename Api::T;
  typename Api::Params p;
  Api::params_default(&p);
  p.field_reference_radius = std::numeric_limits<T>::max();  // B_e (R_ref/R)³ is far beyond T's range
  typename Api::Sim sim;
  std::memset(&sim, 0, sizeof sim);
  LONGS_EQUAL(ATTSIM_NON_FINITE_PARAMETER, Api::init(&sim, &p));
  T q[4];
  LONGS_EQUAL(ATTSIM_NOT_INITIALISED, Api::quaternion(&sim, q));
}

template <typename Api> void check_energy_overflow() {
  using T = typename Api::T;
  typename Api::Params p;
  Api::params_default(&p);
  const T w = std::numeric_limits<T>::max() / T(2);
  p.omega_BN_B[0] = w;  // ½ A ω² is far beyond T's range although ω itself is finite
  CHECK(0.5L * static_cast<long double>(p.inertia[0]) * static_cast<long double>(w) * static_cast<long double>(w) >
        static_cast<long double>(std::numeric_limits<T>::max()));
  typename Api::Sim sim;
  LONGS_EQUAL(ATTSIM_OK, Api::init(&sim, &p));
  T e = T(7);
  LONGS_EQUAL(ATTSIM_NON_FINITE_STATE, Api::energy(&sim, &e));
  CHECK(e == T(7));
}

template <typename Api> void check_torque_overflow() {
  using T = typename Api::T;
  typename Api::Params p;
  Api::params_default(&p);
  p.aero_enabled = 1;
  p.drag_force = std::numeric_limits<T>::max();  // Q r_cp with |r_cp| = 10 m is beyond T's range
  p.center_of_pressure[2] = T(10);
  typename Api::Sim sim;
  LONGS_EQUAL(ATTSIM_OK, Api::init(&sim, &p));
  typename Api::Torques tq, untouched;
  std::memset(&tq, 0x5A, sizeof tq);
  untouched = tq;
  LONGS_EQUAL(ATTSIM_NON_FINITE_STATE, Api::torques(&sim, &tq));
  CHECK(std::memcmp(&tq, &untouched, sizeof tq) == 0);
}

template <typename Api> void check_time_overflow() {
  using T = typename Api::T;
  typename Api::Params p;
  Api::params_default(&p);
  // At rest with no torque and ω0 = sqrt(μ/R³) rounded to 0 (μ the smallest denormal): the state's
  // derivative is exactly zero, so x + dt·f(x) = x however large dt is, and only the clock can overflow.
  p.gravity_gradient_enabled = 0;
  p.mu = std::numeric_limits<T>::denorm_min();
  p.omega_BN_B[0] = p.omega_BN_B[1] = p.omega_BN_B[2] = T(0);
  p.t0 = std::numeric_limits<T>::max() / T(2);
  p.dt = std::numeric_limits<T>::max() / T(2);
  typename Api::Sim sim;
  LONGS_EQUAL(ATTSIM_OK, Api::init(&sim, &p));
  T t0 = T(0), t1 = T(0);
  Api::time(&sim, &t0);
  LONGS_EQUAL(ATTSIM_OK, Api::step(&sim, 0));
  LONGS_EQUAL(ATTSIM_NON_FINITE_STATE, Api::step(&sim, 3));  // t0 + 3 dt = 2 max
  Api::time(&sim, &t1);
  CHECK(t0 == t1);
  LONGS_EQUAL(ATTSIM_SIMULATOR_FAULTED, Api::step(&sim, 1));
}

}  // namespace

TEST_GROUP(CApiFaults){};

TEST(CApiFaults, EveryMisuseReturnsItsCodeAndChangesNothingFloat) { run_table<CApi<float>>(); }
TEST(CApiFaults, EveryMisuseReturnsItsCodeAndChangesNothingDouble) { run_table<CApi<double>>(); }

// The enum has the range of int (ATTSIM_STATUS_INT_RANGE_), so every int is a value a C caller may pass;
// the asan preset's UBSan enum check would report any that were not.
TEST(CApiFaults, StatusNamesOfAnyOtherIntAreUnknown) {
  STRCMP_EQUAL("unknown", attsim_status_name(static_cast<attsim_status>(ATTSIM_INDEFINITE_EDDY_TENSOR + 1)));
  STRCMP_EQUAL("unknown", attsim_status_name(static_cast<attsim_status>(-1)));
  STRCMP_EQUAL("unknown", attsim_status_name(static_cast<attsim_status>(1000)));
  STRCMP_EQUAL("unknown", attsim_status_name(ATTSIM_STATUS_INT_RANGE_));
}

// A field inside T's range whose components, rotated into the body axes, are not: the read-out refuses
// it and writes nothing. B_e (R/r)³ is 0.75 max (it passes the init's range check), so on a polar orbit
// at latitude 45° the radial component 2 B_e (R/r)³ sin φ is beyond max; no torque reads the field.
template <typename Api>
void check_field_body_overflow(attsim_status (*field_body)(const typename Api::Sim*, typename Api::T*)) {
  using T = typename Api::T;
  typename Api::Params p;
  Api::params_default(&p);
  p.magnet_enabled = 0;
  p.shell_enabled = 0;
  p.inclination = T(1.5707963267948966);
  p.arg_latitude0 = T(0.7853981633974483);
  const long double r = static_cast<long double>(p.orbit_radius) / static_cast<long double>(p.field_reference_radius);
  p.field_equatorial = static_cast<T>(0.75L * static_cast<long double>(std::numeric_limits<T>::max()) * r * r * r);
  typename Api::Sim sim;
  LONGS_EQUAL(ATTSIM_OK, Api::init(&sim, &p));
  T B[3] = {T(7), T(7), T(7)};
  LONGS_EQUAL(ATTSIM_NON_FINITE_STATE, field_body(&sim, B));
  CHECK(B[0] == T(7) && B[1] == T(7) && B[2] == T(7));
}

// The faults below were found by tests/fuzz/c_api_fuzzer.cpp (docs/reliability.md, findings fixed).
TEST(CApiFaults, AQuaternionWhoseNormOverflowsIsNeverAcceptedAsZero) {
  check_quaternion_norm_overflow<CApi<float>>(8.0e7f);   // |q| grows ~1e26×: |q|² > FLT_MAX
  check_quaternion_norm_overflow<CApi<double>>(4.0e40);  // |q| grows ~1e157×: |q|² > DBL_MAX
}

TEST(CApiFaults, AFieldScaleBeyondTheRangeIsRejectedAtInit) {
  check_field_scale_overflow<CApi<float>>();
  check_field_scale_overflow<CApi<double>>();
}

TEST(CApiFaults, ABodyFieldBeyondTheRangeIsRefusedNotReturned) {
  check_field_body_overflow<CApi<float>>(attsim_get_field_body_f);
  check_field_body_overflow<CApi<double>>(attsim_get_field_body_d);
}

TEST(CApiFaults, AnEnergyBeyondTheRangeIsRefusedNotReturned) {
  check_energy_overflow<CApi<float>>();
  check_energy_overflow<CApi<double>>();
}

TEST(CApiFaults, ATorqueBeyondTheRangeIsRefusedNotReturned) {
  check_torque_overflow<CApi<float>>();
  check_torque_overflow<CApi<double>>();
}

TEST(CApiFaults, AClockBeyondTheRangeIsRefusedAndTheStateKept) {
  check_time_overflow<CApi<float>>();
  check_time_overflow<CApi<double>>();
}
