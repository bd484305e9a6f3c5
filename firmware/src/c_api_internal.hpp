// c_api_internal.hpp — what the C API's translation units share (c_api.cpp: the standard set;
// c_api_passive.cpp: the passive-magnetic set): the scalar-to-C-type map, the storage header, the
// parameter conversions. Not installed; not part of the API. See c_api.cpp for the storage layout.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <new>
#include <type_traits>

#include "attsim/attsim.h"
#include "attsim/core/assert.hpp"
#include "attsim/sim/simulator.hpp"
#if defined(ATTSIM_C_API_CLOSED_LOOP)
#include "attsim/sim/closed_loop_models.hpp"
#endif

namespace attsim::c_api {

using attsim::Status;

// The simulator behind attsim_sim_f/_d: the standard set (attsim::firmware), or with
// ATTSIM_C_API_CLOSED_LOOP the standard set plus the command inputs (attsim::firmware_closed_loop).
#if defined(ATTSIM_C_API_CLOSED_LOOP)
template <typename T> using Sim = attsim::Simulator<T, attsim::ClosedLoopModels<T>>;
#else
template <typename T> using Sim = attsim::Simulator<T>;
#endif

// What a C API storage holds once initialised: a header, then the simulator. The header comes first:
// slot_in() reads it from the first bytes of the storage.
template <typename SimT> struct SlotOf {
  std::uint32_t magic;   //!< the configuration's magic word once initialised
  std::uint32_t where;   //!< address_tag of the storage it was initialised in
  SimT sim;
};
template <typename T> using Slot = SlotOf<Sim<T>>;

// "ATSF" / "ATSD" in memory order on a little-endian target.
template <typename T> constexpr std::uint32_t kMagic = std::is_same<T, float>::value ? 0x46535441u : 0x44535441u;

// The storage's address folded to 32 bits.
inline std::uint32_t address_tag(const void* storage) {
  const auto a = static_cast<std::uint64_t>(reinterpret_cast<std::uintptr_t>(storage));
  return static_cast<std::uint32_t>(a ^ (a >> 32));
}


template <typename T> struct Api;  // maps a scalar to its C types
template <> struct Api<float> {
  using Params = attsim_params_f;
  using Storage = attsim_sim_f;
  using Torques = attsim_torques_f;
  using PassiveParams = attsim_passive_params_f;
  using PassiveStorage = attsim_passive_sim_f;
  using PassiveTorques = attsim_passive_torques_f;
  using Rod = attsim_rod_f;
};
template <> struct Api<double> {
  using Params = attsim_params_d;
  using Storage = attsim_sim_d;
  using Torques = attsim_torques_d;
  using PassiveParams = attsim_passive_params_d;
  using PassiveStorage = attsim_passive_sim_d;
  using PassiveTorques = attsim_passive_torques_d;
  using Rod = attsim_rod_d;
};

static_assert(sizeof(Slot<float>) <= sizeof(attsim_sim_f), "attsim_sim_f storage too small");
static_assert(sizeof(Slot<double>) <= sizeof(attsim_sim_d), "attsim_sim_d storage too small");
static_assert(alignof(Slot<float>) <= alignof(attsim_sim_f), "attsim_sim_f storage under-aligned");
static_assert(alignof(Slot<double>) <= alignof(attsim_sim_d), "attsim_sim_d storage under-aligned");

inline attsim_status to_c(Status s) { return static_cast<attsim_status>(s); }

template <typename T> void copy3(const attsim::Vec3<T>& v, T out[3]) {
  for (int i = 0; i < 3; ++i) out[i] = v(i);
}
template <typename T> attsim::Vec3<T> vec3(const T in[3]) { return attsim::Vec3<T>(in[0], in[1], in[2]); }

// One field between the C struct and SimulatorParams: a value, a 0/1 switch, or a vector.
template <typename T> void from_c(T& out, const T& in) { out = in; }
inline void from_c(bool& out, int in) { out = in != 0; }
template <typename T, std::size_t N, typename Vec> void from_c(Vec& out, const T (&in)[N]) {
  static_assert(Vec::RowsAtCompileTime == static_cast<int>(N), "vector field of another length");
  for (std::size_t i = 0; i < N; ++i) out(static_cast<Eigen::Index>(i)) = in[i];
}
template <typename T> void to_c(T& out, const T& in) { out = in; }
inline void to_c(int& out, bool in) { out = in ? 1 : 0; }
template <typename T, std::size_t N, typename Vec> void to_c(T (&out)[N], const Vec& in) {
  static_assert(Vec::RowsAtCompileTime == static_cast<int>(N), "vector field of another length");
  for (std::size_t i = 0; i < N; ++i) out[i] = in(static_cast<Eigen::Index>(i));
}

// The COPY fields of attsim/sim/param_list.h, converted one to one; the SHELL ones are below.
#define ATTSIM_COPY_IF_COPY(...) __VA_ARGS__
#define ATTSIM_COPY_IF_SHELL(...)
#define ATTSIM_DEFAULT_FIELD(type, name, dim, via, member, key, doc) ATTSIM_COPY_IF_##via(to_c(p->name, d.member);)
#define ATTSIM_FROM_C_FIELD(type, name, dim, via, member, key, doc) ATTSIM_COPY_IF_##via(from_c(p.member, c.name);)

template <typename T> attsim_status params_default(typename Api<T>::Params* p) {
  if (p == nullptr) return ATTSIM_NULL_ARGUMENT;
  const attsim::SimulatorParams<T> d;
  ATTSIM_PARAM_LIST(ATTSIM_DEFAULT_FIELD, T)
  // The shell's (k, axis) form: no induced magnetization, along body z.
  p->shell_k = T(0);
  for (int i = 0; i < 3; ++i) p->shell_axis[i] = i == 2 ? T(1) : T(0);
  return ATTSIM_OK;
}

template <typename T>
Status to_params(const typename Api<T>::Params& c, attsim::SimulatorParams<T>& p) {
  ATTSIM_PARAM_LIST(ATTSIM_FROM_C_FIELD, T)
  if (p.shell.enabled) {
    const Status s = attsim::make_shell<T>(c.shell_k, vec3<T>(c.shell_axis), p.shell);
    if (s != Status::ok) return s;
  }
  return Status::ok;
}

#undef ATTSIM_FROM_C_FIELD
#undef ATTSIM_DEFAULT_FIELD
#undef ATTSIM_COPY_IF_SHELL
#undef ATTSIM_COPY_IF_COPY

template <typename T> attsim_status init(typename Api<T>::Storage* storage, const typename Api<T>::Params* c) {
  if (storage == nullptr || c == nullptr) return ATTSIM_NULL_ARGUMENT;
  attsim::SimulatorParams<T> p;
  Status s = to_params<T>(*c, p);
  if (s != Status::ok) return to_c(s);
  s = attsim::validate(p);  // validated before the storage is touched, so a rejected init keeps it
  if (s != Status::ok) return to_c(s);
  // cppcheck-suppress legacyUninitvar ; `out` is the placement new's result, initialised by it
  Slot<T>* out = new (&storage->opaque) Slot<T>{};
  [[maybe_unused]] const Status set_up = out->sim.init(p);
  ATTSIM_ASSERT(set_up == Status::ok);  // p validated above
  out->where = address_tag(storage);
  out->magic = kMagic<T>;
  return ATTSIM_OK;
}

// Whether the storage holds a simulator initialised there with this magic: null_argument,
// not_initialised or ok. One out-of-line function for every call of both scalars (flash).
[[gnu::noinline]] inline attsim_status header_status(const void* storage, std::uint32_t magic) {
  if (storage == nullptr) return ATTSIM_NULL_ARGUMENT;
  std::uint32_t header[2];
  std::memcpy(header, storage, sizeof header);
  return header[0] == magic && header[1] == address_tag(storage) ? ATTSIM_OK : ATTSIM_NOT_INITIALISED;
}

// The SlotT in storage when a simulator was initialised there with `magic`, or null with `status` set
// (a const storage gives a const slot).
template <typename SlotT, typename Storage> auto slot_in(Storage* storage, std::uint32_t magic, attsim_status& status) {
  using Out = std::conditional_t<std::is_const<Storage>::value, const SlotT, SlotT>;
  status = header_status(storage, magic);
  if (status != ATTSIM_OK) return static_cast<Out*>(nullptr);
  return std::launder(reinterpret_cast<Out*>(&storage->opaque));
}

// n steps of the SlotT simulator in storage.
template <typename SlotT, typename Storage> attsim_status step_slot(Storage* storage, std::uint32_t magic, std::uint32_t n) {
  attsim_status st;
  SlotT* s = slot_in<SlotT>(storage, magic, st);
  return s == nullptr ? st : to_c(s->sim.step(n));
}

// Calls f(sim) on the initialised SlotT simulator in storage after checking the output pointer.
template <typename SlotT, typename Storage, typename Out, typename F>
attsim_status read_slot(const Storage* storage, std::uint32_t magic, const Out* out, F f) {
  attsim_status st;
  const SlotT* s = slot_in<SlotT>(storage, magic, st);
  if (s == nullptr) return st;
  if (out == nullptr) return ATTSIM_NULL_ARGUMENT;
  return f(s->sim);
}

// The standard set's storage (attsim_sim_f/_d).
template <typename T> attsim_status step(typename Api<T>::Storage* storage, std::uint32_t n) {
  return step_slot<Slot<T>>(storage, kMagic<T>, n);
}
template <typename T, typename Out, typename F>
attsim_status read(const typename Api<T>::Storage* storage, const Out* out, F f) {
  return read_slot<Slot<T>>(storage, kMagic<T>, out, f);
}


// The read-outs every configuration offers, as the f of read_slot: q_OB, omega_BN_B, the angles, t.
template <typename T> auto quaternion_into(T q_OB[4]) {
  return [q_OB](const auto& m) {
    const attsim::Vec4<T> q = m.q_OB();
    for (int i = 0; i < 4; ++i) q_OB[i] = q(i);
    return ATTSIM_OK;
  };
}
template <typename T> auto rate_into(T omega_BN_B[3]) {
  return [omega_BN_B](const auto& m) {
    copy3<T>(m.omega_BN_B(), omega_BN_B);
    return ATTSIM_OK;
  };
}
template <typename T> auto angles_into(T angles[3]) {
  return [angles](const auto& m) {
    copy3<T>(m.angles(), angles);
    return ATTSIM_OK;
  };
}
template <typename T> auto time_into(T* t) {
  return [t](const auto& m) {
    *t = m.time();
    return ATTSIM_OK;
  };
}

// v into out[0..2], or ATTSIM_NON_FINITE_STATE (nothing written) when v overflowed.
template <typename T> attsim_status finite_out(const attsim::Vec3<T>& v, T out[3]) {
  if (!attsim::all_finite(v)) return ATTSIM_NON_FINITE_STATE;
  copy3<T>(v, out);
  return ATTSIM_OK;
}

// The standard torques of telemetry tt into out; ATTSIM_NON_FINITE_STATE (nothing written) on overflow.
template <typename T, typename Telemetry, typename Out> attsim_status torques_out(const Telemetry& tt, Out& out) {
  for (const attsim::Vec3<T>& v : tt.each)
    if (!attsim::all_finite(v)) return ATTSIM_NON_FINITE_STATE;
  if (!attsim::all_finite(tt.total)) return ATTSIM_NON_FINITE_STATE;
  copy3<T>(tt.template of<attsim::GravityGradient<T>>(), out.gravity_gradient);
  copy3<T>(tt.template of<attsim::PermanentDipole<T>>(), out.magnet);
  copy3<T>(tt.template of<attsim::InducedMagnetization<T>>(), out.shell);
  copy3<T>(tt.template of<attsim::AerodynamicDrag<T>>(), out.aero);
  copy3<T>(tt.total, out.total);
  return ATTSIM_OK;
}

}  // namespace attsim::c_api
