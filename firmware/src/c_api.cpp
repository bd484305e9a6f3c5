// c_api.cpp — the extern "C" API of attsim/attsim.h over attsim::Simulator<T>.
//
// Compiled twice: as attsim::firmware over the standard models, and with ATTSIM_C_API_CLOSED_LOOP as
// attsim::firmware_closed_loop over ClosedLoopModels, which adds the command inputs (attsim_set_command_*).
//
// The opaque storage holds a Slot: a header written last by a successful init, then the simulator
// itself, constructed in place. The header is a magic word per scalar (so zeroed storage, garbage, or
// the other scalar's storage is reported as not_initialised) and the storage's own address folded to
// 32 bits (so a byte copy of an initialised storage elsewhere is not taken for a simulator). It is read
// with memcpy, as bytes of the caller's storage, before anything is accessed as a Slot. Nothing here
// allocates. The passive-magnetic storage (c_api_passive.cpp) has the same header with magic words of
// its own.
#include "c_api_internal.hpp"

using namespace attsim::c_api;  // NOLINT(google-build-using-namespace): the shared C API helpers

#if defined(ATTSIM_C_API_CLOSED_LOOP)
namespace {
// Calls f(sim, v) on an initialised simulator with the command v read from `in` (checked first).
template <typename T, typename F> attsim_status command(typename Api<T>::Storage* storage, const T* in, F f) {
  attsim_status st;
  Slot<T>* s = slot_in<Slot<T>>(storage, kMagic<T>, st);
  if (s == nullptr) return st;
  if (in == nullptr) return ATTSIM_NULL_ARGUMENT;
  return to_c(f(s->sim, vec3<T>(in)));
}
}  // namespace
#endif

extern "C" {

const char* attsim_status_name(attsim_status s) { return attsim::status_name(static_cast<Status>(s)); }

// NOLINTBEGIN(bugprone-macro-parentheses): S is a name suffix and T a type, neither an expression.
#if defined(ATTSIM_C_API_CLOSED_LOOP)
#define ATTSIM_DEFINE_COMMANDS(S, T)                                                                     \
  attsim_status attsim_set_command_dipole_##S(attsim_sim_##S* sim, const T m_B[3]) {                     \
    return command<T>(sim, m_B, [](Sim<T>& m, const attsim::Vec3<T>& v) { return m.set_command_dipole(v); }); \
  }                                                                                                      \
  attsim_status attsim_set_command_torque_##S(attsim_sim_##S* sim, const T tau_B[3]) {                   \
    return command<T>(sim, tau_B, [](Sim<T>& m, const attsim::Vec3<T>& v) { return m.set_command_torque(v); }); \
  }
#else
#define ATTSIM_DEFINE_COMMANDS(S, T)
#endif

#define ATTSIM_DEFINE_C_API(S, T)                                                                        \
  attsim_status attsim_params_default_##S(attsim_params_##S* p) { return params_default<T>(p); }        \
  attsim_status attsim_init_##S(attsim_sim_##S* sim, const attsim_params_##S* p) { return init<T>(sim, p); } \
  attsim_status attsim_step_##S(attsim_sim_##S* sim, uint32_t n) { return step<T>(sim, n); }            \
  attsim_status attsim_get_quaternion_##S(const attsim_sim_##S* sim, T q_OB[4]) {                       \
    return read<T>(sim, q_OB, quaternion_into<T>(q_OB));                                                \
  }                                                                                                    \
  attsim_status attsim_get_rate_##S(const attsim_sim_##S* sim, T omega_BN_B[3]) {                       \
    return read<T>(sim, omega_BN_B, rate_into<T>(omega_BN_B));                                          \
  }                                                                                                    \
  attsim_status attsim_get_angles_##S(const attsim_sim_##S* sim, T angles[3]) {                         \
    return read<T>(sim, angles, angles_into<T>(angles));                                                \
  }                                                                                                    \
  attsim_status attsim_get_time_##S(const attsim_sim_##S* sim, T* t) {                                  \
    return read<T>(sim, t, time_into<T>(t));                                                            \
  }                                                                                                    \
  attsim_status attsim_get_energy_##S(const attsim_sim_##S* sim, T* energy) {                           \
    return read<T>(sim, energy, [&](const Sim<T>& m) { return to_c(m.energy(*energy)); }); \
  }                                                                                                    \
  attsim_status attsim_get_torques_##S(const attsim_sim_##S* sim, attsim_torques_##S* out) {            \
    return read<T>(sim, out, [&](const Sim<T>& m) { return torques_out<T>(m.torques(), *out); }); \
  }                                                                                                    \
  attsim_status attsim_get_field_body_##S(const attsim_sim_##S* sim, T B_B[3]) {                        \
    return read<T>(sim, B_B, [&](const Sim<T>& m) { return finite_out<T>(m.field_body(), B_B); });     \
  }                                                                                                    \
  ATTSIM_DEFINE_COMMANDS(S, T)

ATTSIM_DEFINE_C_API(f, float)
ATTSIM_DEFINE_C_API(d, double)
// NOLINTEND(bugprone-macro-parentheses)

}  // extern "C"
