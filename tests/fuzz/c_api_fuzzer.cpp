// c_api_fuzzer.cpp — libFuzzer target: arbitrary parameter structs through the C API's init and step.
//
// Input layout (every byte string is valid; missing bytes read as zero):
//   byte 0        bit 0: scalar (0 float, 1 double); bits 1-2: storage before the first init
//                 (0 zeroed, 1 filled with 0xA5 garbage, 2 or 3 initialised with the defaults)
//   byte 1        number of parameter edits E (0..31), then E edits: a field byte and its value bytes
//                 (FuzzInput::scalar for the 31 scalar fields, one signed byte for the 4 enable flags)
//   the rest      up to 16 operations: step(0..63), step(absurd n), re-init with one more edit
// The parameters start from the C API's defaults with every torque switched on at the default
// satellite's values, so that a few edits reach any corner.
//
// What counts as a failure (the process aborts and libFuzzer keeps the input):
//   - init accepts parameters that the rules of the firmware's contract reject (checked here from the
//     contract's wording, not by calling the firmware's validation), or returns a code that is not a
//     parameter error;
//   - after an accepted init or step, a read-out returned with ATTSIM_OK (quaternion, rate, angles,
//     time, energy, torques) is non-finite, |q| differs from 1 beyond normalisation round-off, or the
//     time is not t0 + k·dt; energy and torques may instead be refused with ATTSIM_NON_FINITE_STATE
//     when they overflow at a finite state, and must then write nothing;
//   - a rejected call changes the simulator (storage bytes, or the state read back);
//   - a step after a failed step is not refused; any crash, hang or sanitizer report.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <type_traits>

#include "attsim/attsim.h"
#include "attsim/sim/param_list.h"
#include "fuzz/c_api_traits.hpp"
#include "fuzz/fuzz_input.hpp"

namespace {

using attsim::fuzz::CApi;
using attsim::fuzz::FuzzInput;

[[noreturn]] void fail(const char* scalar, const char* what, int detail) {
  std::fprintf(stderr, "c_api_fuzzer [%s]: %s (%d)\n", scalar, what, detail);
  std::abort();
}

#define FUZZ_CHECK(cond, what, detail) \
  do {                                 \
    if (!(cond)) fail(Api::name, what, static_cast<int>(detail)); \
  } while (0)

constexpr std::uint32_t kMaxStepsPerCall = 1u << 24;  // the C API's documented per-call limit
constexpr long double kEarthRadius = 6378137.0L;      // [m] the lowest accepted orbit radius

template <typename T> bool finite(T x) { return std::isfinite(x); }
template <typename T> long double wide(T x) { return static_cast<long double>(x); }  // exact widening
template <typename T> bool finite_n(const T* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!finite(v[i])) return false;
  return true;
}

/// The parameter struct's scalars and flags, addressable by index: every scalar of
/// attsim/sim/param_list.h in list order, then the rate about the orbit normal and the step once more
/// (they matter most); the switches in list order after them. make_c_api_seeds.py names these indices.
template <typename Api> struct Fields {
  using T = typename Api::T;
  using P = typename Api::Params;
#define ATTSIM_FUZZ_COUNT_SCALARS(type, name, dim, via, member, key, doc) \
  +(std::is_same_v<type, int> ? 0 : int(sizeof(P::name) / sizeof(type)))
#define ATTSIM_FUZZ_COUNT_FLAGS(type, name, dim, via, member, key, doc) +(std::is_same_v<type, int> ? 1 : 0)
  static constexpr int scalars = 2 ATTSIM_PARAM_LIST(ATTSIM_FUZZ_COUNT_SCALARS, T);  //!< scalar entries
  static constexpr int flags = 0 ATTSIM_PARAM_LIST(ATTSIM_FUZZ_COUNT_FLAGS, T);      //!< enable flags
#undef ATTSIM_FUZZ_COUNT_FLAGS
#undef ATTSIM_FUZZ_COUNT_SCALARS
  T* scalar[static_cast<std::size_t>(scalars)];  //!< pointers into the struct
  int* flag[static_cast<std::size_t>(flags)];    //!< pointers into the struct

  explicit Fields(P& p) {
#define ATTSIM_FUZZ_FIELD(type, name, dim, via, member, key, doc) add(p.name);
    ATTSIM_PARAM_LIST(ATTSIM_FUZZ_FIELD, T)
#undef ATTSIM_FUZZ_FIELD
    add(p.omega_BN_B[1]);
    add(p.dt);
    if (ns_ != scalars || nf_ != flags) std::abort();
  }

 private:
  void add(T& v) { scalar[ns_++] = &v; }
  template <std::size_t N> void add(T (&v)[N]) {
    for (T& x : v) add(x);
  }
  void add(int& v) { flag[nf_++] = &v; }

  int ns_ = 0;  //!< scalars added
  int nf_ = 0;  //!< flags added
};

/// Applies one edit read from `in` to p.
template <typename Api> void edit(FuzzInput& in, typename Api::Params& p) {
  using T = typename Api::T;
  Fields<Api> f(p);
  const int which = in.byte() % (Fields<Api>::scalars + Fields<Api>::flags);
  if (which < Fields<Api>::scalars) {
    T* x = f.scalar[which];
    *x = in.scalar<T>(*x == T(0) ? T(1) : *x);
  } else {
    *f.flag[which - Fields<Api>::scalars] = static_cast<std::int8_t>(in.byte());
  }
}

/// The defaults with every torque on at the default satellite's values.
template <typename Api> typename Api::Params start_params() {
  using T = typename Api::T;
  typename Api::Params p;
  if (Api::params_default(&p) != ATTSIM_OK) std::abort();
  p.magnet_enabled = 1;
  p.magnet_dipole[2] = T(0.3);
  p.shell_enabled = 1;
  p.shell_k = T(200);
  p.aero_enabled = 1;
  p.drag_force = T(1e-6);
  p.center_of_pressure[0] = T(0.02);
  p.omega_BN_B[1] = T(1.1e-3);
  return p;
}

/// The contract's acceptance rules (docs/model.md §10), written out independently.
template <typename T, typename P> bool contract_accepts(const P& p) {
  using L = long double;
  if (!finite_n(p.inertia, 3) || !finite(p.orbit_radius) || !finite(p.inclination) || !finite(p.arg_latitude0) ||
      !finite(p.mu) || !finite(p.field_equatorial) || !finite(p.field_reference_radius) || !finite_n(p.q_OB, 4) ||
      !finite_n(p.omega_BN_B, 3) || !finite(p.dt) || !finite(p.t0))
    return false;
  const L A = wide(p.inertia[0]), B = wide(p.inertia[1]), C = wide(p.inertia[2]);
  if (!(A > 0 && B > 0 && C > 0)) return false;
  const L slack = 1.0L - 16.0L * static_cast<L>(std::numeric_limits<T>::epsilon());  // equality allowed
  if (A + B < C * slack || B + C < A * slack || C + A < B * slack) return false;
  if (!(p.dt > T(0)) || !(p.mu > T(0)) || !(p.field_reference_radius > T(0))) return false;
  if (!(static_cast<L>(p.orbit_radius) >= kEarthRadius)) return false;
  if (p.q_OB[0] == T(0) && p.q_OB[1] == T(0) && p.q_OB[2] == T(0) && p.q_OB[3] == T(0)) return false;
  if (p.magnet_enabled != 0 && !finite_n(p.magnet_dipole, 3)) return false;
  if (p.shell_enabled != 0) {
    if (!finite(p.shell_k) || !finite_n(p.shell_axis, 3)) return false;
    if (p.shell_axis[0] == T(0) && p.shell_axis[1] == T(0) && p.shell_axis[2] == T(0)) return false;
  }
  if (p.aero_enabled != 0 && (!finite(p.drag_force) || !(p.drag_force >= T(0)) || !finite_n(p.center_of_pressure, 3)))
    return false;
  return true;
}

bool is_parameter_error(attsim_status s) {
  switch (s) {
    case ATTSIM_NON_FINITE_PARAMETER:
    case ATTSIM_NON_POSITIVE_INERTIA:
    case ATTSIM_INERTIA_TRIANGLE_VIOLATED:
    case ATTSIM_INVALID_TIME_STEP:
    case ATTSIM_ORBIT_BELOW_SURFACE:
    case ATTSIM_NON_POSITIVE_GRAVITY_CONSTANT:
    case ATTSIM_NON_POSITIVE_FIELD_RADIUS:
    case ATTSIM_INVALID_INITIAL_QUATERNION:
    case ATTSIM_ZERO_SHELL_AXIS:
    case ATTSIM_ASYMMETRIC_SUSCEPTIBILITY:
    case ATTSIM_NEGATIVE_DRAG_FORCE:
      return true;
    default:
      return false;
  }
}

/// Everything the C API reads back, for bitwise before/after comparisons.
template <typename Api> struct Readout {
  using T = typename Api::T;
  T q[4];                        //!< q_OB
  T w[3];                        //!< omega_BN_B [rad/s]
  T angles[3];                   //!< [rad]
  T t;                           //!< [s]
  T e;                           //!< [J] when energy_status is ok
  attsim_status energy_status;   //!< ok, energy_undefined, or non_finite_state (E overflows)
  typename Api::Torques torques; //!< [N m] when torques_status is ok
  attsim_status torques_status;  //!< ok, or non_finite_state (a torque overflows)

  bool same_state(const Readout& o) const {
    return std::memcmp(q, o.q, sizeof q) == 0 && std::memcmp(w, o.w, sizeof w) == 0 &&
           std::memcmp(&t, &o.t, sizeof t) == 0;
  }
};

/// Reads everything back from an initialised simulator and checks it is finite and normalised.
template <typename Api> Readout<Api> read_and_check(const typename Api::Sim& sim, bool magnetic) {
  using T = typename Api::T;
  Readout<Api> r{};
  FUZZ_CHECK(Api::quaternion(&sim, r.q) == ATTSIM_OK, "quaternion read-out refused", 0);
  FUZZ_CHECK(Api::rate(&sim, r.w) == ATTSIM_OK, "rate read-out refused", 0);
  FUZZ_CHECK(Api::angles(&sim, r.angles) == ATTSIM_OK, "angles read-out refused", 0);
  FUZZ_CHECK(Api::time(&sim, &r.t) == ATTSIM_OK, "time read-out refused", 0);
  // Energy and torques may overflow at a finite state: then they are refused and nothing is written.
  typename Api::Torques sentinel_torques;
  std::memset(&sentinel_torques, 0x5A, sizeof sentinel_torques);
  r.torques = sentinel_torques;
  r.torques_status = Api::torques(&sim, &r.torques);
  FUZZ_CHECK(r.torques_status == ATTSIM_OK || r.torques_status == ATTSIM_NON_FINITE_STATE,
             "torque read-out: unexpected status", r.torques_status);
  if (r.torques_status != ATTSIM_OK)
    FUZZ_CHECK(std::memcmp(&r.torques, &sentinel_torques, sizeof r.torques) == 0, "refused torque read-out wrote", 0);
  T sentinel_e;
  std::memset(&sentinel_e, 0x5A, sizeof sentinel_e);
  r.e = sentinel_e;
  r.energy_status = Api::energy(&sim, &r.e);
  FUZZ_CHECK(r.energy_status == ATTSIM_OK || r.energy_status == ATTSIM_NON_FINITE_STATE ||
                 (r.energy_status == ATTSIM_ENERGY_UNDEFINED && magnetic),
             "energy read-out: unexpected status", r.energy_status);
  if (r.energy_status != ATTSIM_OK)
    FUZZ_CHECK(std::memcmp(&r.e, &sentinel_e, sizeof r.e) == 0, "refused energy read-out wrote", 0);

  FUZZ_CHECK(finite_n(r.q, 4), "accepted state has a non-finite quaternion", 0);
  // A normalised quaternion: | |q| - 1 | within a few units of round-off of the normalisation.
  long double n2 = 0;
  for (int i = 0; i < 4; ++i) n2 += wide(r.q[i]) * wide(r.q[i]);
  const long double eps = wide(std::numeric_limits<T>::epsilon());
  FUZZ_CHECK(std::fabs(std::sqrt(n2) - 1.0L) <= 4 * eps, "quaternion not normalised", 0);
  FUZZ_CHECK(finite_n(r.w, 3), "accepted state has a non-finite rate", 0);
  FUZZ_CHECK(finite_n(r.angles, 3), "accepted state has non-finite angles", 0);
  FUZZ_CHECK(finite(r.t), "accepted state has a non-finite time", 0);
  FUZZ_CHECK(r.energy_status != ATTSIM_OK || finite(r.e), "accepted state has a non-finite energy", 0);
  const typename Api::Torques& tq = r.torques;
  FUZZ_CHECK(r.torques_status != ATTSIM_OK || (finite_n(tq.gravity_gradient, 3) && finite_n(tq.magnet, 3) &&
                                               finite_n(tq.shell, 3) && finite_n(tq.aero, 3) && finite_n(tq.total, 3)),
             "accepted state has a non-finite torque", 0);
  return r;
}

/// The initial attitude the contract asks for: the input quaternion divided by its norm.
template <typename Api> void check_initial_state(const typename Api::Params& p, const Readout<Api>& r) {
  using T = typename Api::T;
  long double n2 = 0, big = 0;
  for (int i = 0; i < 4; ++i) big = std::fmax(big, std::fabs(wide(p.q_OB[i])));
  for (int i = 0; i < 4; ++i) n2 += (wide(p.q_OB[i]) / big) * (wide(p.q_OB[i]) / big);
  const long double eps = wide(std::numeric_limits<T>::epsilon());
  for (int i = 0; i < 4; ++i)
    FUZZ_CHECK(std::fabs(wide(r.q[i]) - wide(p.q_OB[i]) / big / std::sqrt(n2)) <= 4 * eps,
               "initial quaternion is not q/|q|", i);
  FUZZ_CHECK(std::memcmp(r.w, p.omega_BN_B, sizeof r.w) == 0, "initial rate differs from the parameter", 0);
  FUZZ_CHECK(r.t == p.t0, "initial time differs from t0", 0);
}

template <typename Api> void run(FuzzInput& in, std::uint8_t head) {
  using T = typename Api::T;
  using Sim = typename Api::Sim;
  const typename Api::Params start = start_params<Api>();
  static Sim sim;  // static: the storage is what a flight program would declare
  const unsigned pre = (head >> 1) & 3u;
  bool initialised = false;
  if (pre == 0) {
    std::memset(&sim, 0, sizeof sim);
  } else if (pre == 1) {
    std::memset(&sim, 0xA5, sizeof sim);
  } else {
    FUZZ_CHECK(Api::init(&sim, &start) == ATTSIM_OK, "defaults rejected", 0);
    initialised = true;
  }

  typename Api::Params p = start;
  const int edits = in.byte() % 32;
  for (int i = 0; i < edits; ++i) edit<Api>(in, p);

  bool faulted = false;
  std::uint64_t ticks = 0;
  typename Api::Params active = start;  // the parameters the simulator runs with

  // init: accepted only when the contract accepts; rejected without touching the storage.
  auto try_init = [&](const typename Api::Params& cand) {
    Sim before;
    std::memcpy(&before, &sim, sizeof sim);
    const attsim_status s = Api::init(&sim, &cand);
    if (s == ATTSIM_OK) {
      FUZZ_CHECK(contract_accepts<T>(cand), "init accepted parameters the contract rejects", 0);
      initialised = true;
      faulted = false;
      ticks = 0;
      active = cand;
      const bool magnetic = cand.magnet_enabled != 0 || cand.shell_enabled != 0;
      check_initial_state<Api>(cand, read_and_check<Api>(sim, magnetic));
    } else {
      FUZZ_CHECK(is_parameter_error(s), "init returned a non-parameter status", s);
      FUZZ_CHECK(std::memcmp(&before, &sim, sizeof sim) == 0, "rejected init changed the storage", s);
    }
  };
  try_init(p);

  for (int op = 0; op < 16 && !in.empty(); ++op) {
    const std::uint8_t code = in.byte();
    if (code % 8u == 7u) {  // re-init with one more edit
      typename Api::Params cand = active;
      edit<Api>(in, cand);
      try_init(cand);
      continue;
    }
    std::uint32_t n = static_cast<std::uint32_t>(in.byte() % 64u);
    if (code % 8u == 6u)  // absurd: just above the limit, or the largest count there is
      n = (code & 0x80u) != 0 ? 0xFFFFFFFFu : kMaxStepsPerCall + 1u + n;
    Sim before;
    std::memcpy(&before, &sim, sizeof sim);
    const bool magnetic = active.magnet_enabled != 0 || active.shell_enabled != 0;
    Readout<Api> r0{};
    if (initialised) r0 = read_and_check<Api>(sim, magnetic);
    const attsim_status s = Api::step(&sim, n);
    if (!initialised) {
      FUZZ_CHECK(s == ATTSIM_NOT_INITIALISED, "step on uninitialised storage not refused", s);
      FUZZ_CHECK(std::memcmp(&before, &sim, sizeof sim) == 0, "refused step changed the storage", s);
      T q[4];
      FUZZ_CHECK(Api::quaternion(&sim, q) == ATTSIM_NOT_INITIALISED, "read-out of uninitialised storage", 0);
      continue;
    }
    if (faulted) {
      FUZZ_CHECK(s == ATTSIM_SIMULATOR_FAULTED, "step after a failed step not refused", s);
      FUZZ_CHECK(std::memcmp(&before, &sim, sizeof sim) == 0, "refused step changed the storage", s);
      continue;
    }
    if (n > kMaxStepsPerCall) {
      FUZZ_CHECK(s == ATTSIM_STEP_COUNT_TOO_LARGE, "absurd step count not refused", s);
      FUZZ_CHECK(std::memcmp(&before, &sim, sizeof sim) == 0, "refused step changed the storage", s);
      continue;
    }
    if (s == ATTSIM_OK) {
      ticks += n;
      const Readout<Api> r1 = read_and_check<Api>(sim, magnetic);
      const T expected_t = active.t0 + static_cast<T>(ticks) * active.dt;
      FUZZ_CHECK(std::memcmp(&r1.t, &expected_t, sizeof expected_t) == 0, "time is not t0 + k dt", 0);
      if (n == 0) FUZZ_CHECK(std::memcmp(&before, &sim, sizeof sim) == 0, "step(0) changed the storage", 0);
    } else {
      FUZZ_CHECK(s == ATTSIM_NON_FINITE_STATE, "step failed with an unexpected status", s);
      const Readout<Api> r1 = read_and_check<Api>(sim, magnetic);
      FUZZ_CHECK(r1.same_state(r0), "failed step changed the state", 0);
      faulted = true;
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  const std::uint8_t head = in.byte();
  if ((head & 1u) == 0)
    run<CApi<float>>(in, head);
  else
    run<CApi<double>>(in, head);
  return 0;
}
