// c_api_passive.cpp — the extern "C" passive-magnetic API of attsim/attsim.h (attsim_passive_*) over
// attsim::Simulator<T, PassiveMagneticModels<T, ATTSIM_ROD_CAPACITY>>. A translation unit of its own, so a
// program that uses only the standard C API links none of it.
#include <cstdint>
#include <new>

#include "attsim/sim/passive_magnetic_models.hpp"
#include "c_api_internal.hpp"

namespace {

using namespace attsim::c_api;  // NOLINT(google-build-using-namespace): the shared C API helpers

static_assert(ATTSIM_ROD_CAPACITY == attsim::default_rod_capacity, "the C API's rod capacity is the C++ default");
template <typename T> using PassiveSim = attsim::Simulator<T, attsim::PassiveMagneticModels<T, ATTSIM_ROD_CAPACITY>>;

// The same header as the standard Slot (c_api_internal.hpp), with magic words of its own.
template <typename T> using PassiveSlot = SlotOf<PassiveSim<T>>;

// "ATPF" / "ATPD" in memory order on a little-endian target.
template <typename T>
constexpr std::uint32_t kPassiveMagic = std::is_same<T, float>::value ? 0x46505441u : 0x44505441u;

static_assert(sizeof(PassiveSlot<float>) <= sizeof(attsim_passive_sim_f), "attsim_passive_sim_f storage too small");
static_assert(sizeof(PassiveSlot<double>) <= sizeof(attsim_passive_sim_d), "attsim_passive_sim_d storage too small");
static_assert(alignof(PassiveSlot<float>) <= alignof(attsim_passive_sim_f), "attsim_passive_sim_f under-aligned");
static_assert(alignof(PassiveSlot<double>) <= alignof(attsim_passive_sim_d), "attsim_passive_sim_d under-aligned");

// --- The passive-magnetic set -------------------------------------------------------------------

template <typename T> attsim_status passive_params_default(typename Api<T>::PassiveParams* p) {
  if (p == nullptr) return ATTSIM_NULL_ARGUMENT;
  params_default<T>(&p->standard);
  p->rods_enabled = 0;
  p->rod_count = 0;
  for (typename Api<T>::Rod& r : p->rods) {
    r.axis[0] = T(1);
    r.axis[1] = r.axis[2] = T(0);
    r.volume = r.coercivity = r.remanence = r.saturation = T(0);
    r.has_initial_flux_density = 0;
    r.initial_flux_density = T(0);
  }
  p->eddy_enabled = 0;
  for (T& m : p->eddy_tensor) m = T(0);
  return ATTSIM_OK;
}

template <typename T>
void to_models(const typename Api<T>::PassiveParams& c, attsim::HysteresisRods<T, ATTSIM_ROD_CAPACITY>& rods,
               attsim::EddyCurrentDamping<T>& eddy) {
  rods.enabled = c.rods_enabled != 0;
  rods.count = c.rod_count;
  for (int i = 0; i < ATTSIM_ROD_CAPACITY; ++i) {
    const typename Api<T>::Rod& r = c.rods[i];
    attsim::HysteresisRod<T>& m = rods.rods[i];
    m.axis_B = vec3<T>(r.axis);
    m.volume = r.volume;
    m.coercivity = r.coercivity;
    m.remanence = r.remanence;
    m.saturation = r.saturation;
    m.has_initial_flux_density = r.has_initial_flux_density != 0;
    m.initial_flux_density = r.initial_flux_density;
  }
  eddy.enabled = c.eddy_enabled != 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) eddy.M(i, j) = c.eddy_tensor[3 * i + j];
}

// The models of c, validated, then the simulator set up in storage (p is valid). A frame of its own: the
// rods with their coefficients are the largest local of an init (every frame stays within the targets'
// -Wstack-usage bound).
template <typename T>
[[gnu::noinline]] attsim_status passive_build(typename Api<T>::PassiveStorage* storage,
                                              const typename Api<T>::PassiveParams& c,
                                              const attsim::SimulatorParams<T>& p) {
  attsim::HysteresisRods<T, ATTSIM_ROD_CAPACITY> rods;
  attsim::EddyCurrentDamping<T> eddy;
  to_models<T>(c, rods, eddy);
  Status s = rods.validate();
  if (s != Status::ok || (s = eddy.validate()) != Status::ok) return to_c(s);
  // Default-initialised in place (no temporary of the slot's size on the stack).
  PassiveSlot<T>* out = new (&storage->opaque) PassiveSlot<T>;
  [[maybe_unused]] const Status set_up = out->sim.init(p, rods, eddy);
  ATTSIM_ASSERT(set_up == Status::ok);  // p, rods and eddy validated before
  out->where = address_tag(storage);
  out->magic = kPassiveMagic<T>;
  return ATTSIM_OK;
}

template <typename T>
attsim_status passive_init(typename Api<T>::PassiveStorage* storage, const typename Api<T>::PassiveParams* c) {
  if (storage == nullptr || c == nullptr) return ATTSIM_NULL_ARGUMENT;
  attsim::SimulatorParams<T> p;
  Status s = to_params<T>(c->standard, p);
  if (s != Status::ok) return to_c(s);
  if ((s = attsim::validate(p)) != Status::ok) return to_c(s);
  return passive_build<T>(storage, *c, p);
}

template <typename T> attsim_status passive_step(typename Api<T>::PassiveStorage* storage, std::uint32_t n) {
  return step_slot<PassiveSlot<T>>(storage, kPassiveMagic<T>, n);
}

template <typename T, typename Out, typename F>
attsim_status passive_read(const typename Api<T>::PassiveStorage* storage, const Out* out, F f) {
  return read_slot<PassiveSlot<T>>(storage, kPassiveMagic<T>, out, f);
}

template <typename T> attsim_status passive_torques_out(const PassiveSim<T>& m, typename Api<T>::PassiveTorques& out) {
  const auto tt = m.torques();
  typename Api<T>::PassiveTorques r;
  const attsim_status st = torques_out<T>(tt, r.standard);
  if (st != ATTSIM_OK) return st;
  copy3<T>(tt.template of<attsim::HysteresisRods<T, ATTSIM_ROD_CAPACITY>>(), r.rods);
  copy3<T>(tt.template of<attsim::EddyCurrentDamping<T>>(), r.eddy);
  out = r;
  return ATTSIM_OK;
}

}  // namespace

extern "C" {

// NOLINTBEGIN(bugprone-macro-parentheses): S is a name suffix and T a type, neither an expression.
#define ATTSIM_DEFINE_PASSIVE_C_API(S, T)                                                                \
  attsim_status attsim_passive_params_default_##S(attsim_passive_params_##S* p) { return passive_params_default<T>(p); } \
  attsim_status attsim_passive_init_##S(attsim_passive_sim_##S* sim, const attsim_passive_params_##S* p) { \
    return passive_init<T>(sim, p);                                                                    \
  }                                                                                                    \
  attsim_status attsim_passive_step_##S(attsim_passive_sim_##S* sim, uint32_t n) { return passive_step<T>(sim, n); } \
  attsim_status attsim_passive_get_quaternion_##S(const attsim_passive_sim_##S* sim, T q_OB[4]) {       \
    return passive_read<T>(sim, q_OB, quaternion_into<T>(q_OB));                                        \
  }                                                                                                    \
  attsim_status attsim_passive_get_rate_##S(const attsim_passive_sim_##S* sim, T omega_BN_B[3]) {       \
    return passive_read<T>(sim, omega_BN_B, rate_into<T>(omega_BN_B));                                  \
  }                                                                                                    \
  attsim_status attsim_passive_get_angles_##S(const attsim_passive_sim_##S* sim, T angles[3]) {         \
    return passive_read<T>(sim, angles, angles_into<T>(angles));                                        \
  }                                                                                                    \
  attsim_status attsim_passive_get_time_##S(const attsim_passive_sim_##S* sim, T* t) {                  \
    return passive_read<T>(sim, t, time_into<T>(t));                                                    \
  }                                                                                                    \
  attsim_status attsim_passive_get_energy_##S(const attsim_passive_sim_##S* sim, T* energy) {           \
    return passive_read<T>(sim, energy, [&](const PassiveSim<T>& m) { return to_c(m.energy(*energy)); }); \
  }                                                                                                    \
  attsim_status attsim_passive_get_torques_##S(const attsim_passive_sim_##S* sim, attsim_passive_torques_##S* out) { \
    return passive_read<T>(sim, out, [&](const PassiveSim<T>& m) { return passive_torques_out<T>(m, *out); }); \
  }                                                                                                    \
  attsim_status attsim_passive_get_rods_##S(const attsim_passive_sim_##S* sim, T B[ATTSIM_ROD_CAPACITY], \
                                            uint32_t* held) {                                          \
    return passive_read<T>(sim, B, [&](const PassiveSim<T>& m) {                                       \
      if (held == nullptr) return ATTSIM_NULL_ARGUMENT;                                                \
      const T* s = m.template state_of<attsim::HysteresisRods<T, ATTSIM_ROD_CAPACITY>>();               \
      for (int i = 0; i < ATTSIM_ROD_CAPACITY; ++i) B[i] = s[i];                                       \
      *held = m.held_mask();                                                                           \
      return ATTSIM_OK;                                                                                \
    });                                                                                                \
  }

ATTSIM_DEFINE_PASSIVE_C_API(f, float)
ATTSIM_DEFINE_PASSIVE_C_API(d, double)
// NOLINTEND(bugprone-macro-parentheses)

}  // extern "C"
