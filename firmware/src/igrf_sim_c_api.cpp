// igrf_sim_c_api.cpp — the extern "C" attsim_igrf_sim_* API of attsim/attsim_igrf.h over
// attsim::Simulator<T, StandardModels<T>, IgrfField<T, 13>>. A translation unit of its own, so a program
// that uses only the standard C API links none of it (nor the coefficient tables).
//
// The storage holds the same header as the standard simulator's (c_api.cpp) with magic words of its own,
// then the simulator, constructed in place once everything is validated. Nothing here allocates.
#include <cstdint>
#include <new>

#include "attsim/attsim_igrf.h"
#include "attsim/field/igrf_field.hpp"
#include "c_api_internal.hpp"

namespace {

using namespace attsim::c_api;  // NOLINT(google-build-using-namespace): the shared C API helpers

template <typename T> using IgrfSim = attsim::Simulator<T, attsim::StandardModels<T>, attsim::IgrfField<T, attsim::igrf14::max_degree>>;
template <typename T> using IgrfSimSlot = SlotOf<IgrfSim<T>>;

template <typename T> struct IgrfApi;  // maps a scalar to its C types
template <> struct IgrfApi<float> {
  using Params = attsim_igrf_sim_params_f;
  using Storage = attsim_igrf_sim_f;
};
template <> struct IgrfApi<double> {
  using Params = attsim_igrf_sim_params_d;
  using Storage = attsim_igrf_sim_d;
};

// "ATIF" / "ATID" in memory order on a little-endian target.
template <typename T>
constexpr std::uint32_t kIgrfSimMagic = std::is_same<T, float>::value ? 0x46495441u : 0x44495441u;

static_assert(sizeof(IgrfSimSlot<float>) <= sizeof(attsim_igrf_sim_f), "attsim_igrf_sim_f storage too small");
static_assert(sizeof(IgrfSimSlot<double>) <= sizeof(attsim_igrf_sim_d), "attsim_igrf_sim_d storage too small");
static_assert(alignof(IgrfSimSlot<float>) <= alignof(attsim_igrf_sim_f), "attsim_igrf_sim_f under-aligned");
static_assert(alignof(IgrfSimSlot<double>) <= alignof(attsim_igrf_sim_d), "attsim_igrf_sim_d under-aligned");

template <typename T> attsim_status igrf_params_default(typename IgrfApi<T>::Params* p) {
  if (p == nullptr) return ATTSIM_NULL_ARGUMENT;
  params_default<T>(&p->standard);
  const attsim::IgrfFieldParams<T> d;
  p->raan = d.raan;
  p->epoch = d.epoch;
  p->era_at_epoch = d.era_at_epoch;
  return ATTSIM_OK;
}

template <typename T>
attsim_status igrf_init(typename IgrfApi<T>::Storage* storage, const typename IgrfApi<T>::Params* c) {
  if (storage == nullptr || c == nullptr) return ATTSIM_NULL_ARGUMENT;
  attsim::SimulatorParams<T> p;
  Status s = to_params<T>(c->standard, p);
  if (s != Status::ok || (s = attsim::validate(p)) != Status::ok) return to_c(s);
  attsim::IgrfFieldParams<T> field;
  field.raan = c->raan;
  field.epoch = c->epoch;
  field.era_at_epoch = c->era_at_epoch;
  if ((s = field.validate()) != Status::ok) return to_c(s);
  // Everything is valid: the storage is written from here on (default-initialised in place).
  IgrfSimSlot<T>* out = new (&storage->opaque) IgrfSimSlot<T>;
  [[maybe_unused]] const Status set_up = out->sim.init(p, field);
  ATTSIM_ASSERT(set_up == Status::ok);  // p and field validated above
  out->where = address_tag(storage);
  out->magic = kIgrfSimMagic<T>;
  return ATTSIM_OK;
}

template <typename T, typename Out, typename F>
attsim_status igrf_read(const typename IgrfApi<T>::Storage* storage, const Out* out, F f) {
  return read_slot<IgrfSimSlot<T>>(storage, kIgrfSimMagic<T>, out, f);
}

}  // namespace

extern "C" {

// NOLINTBEGIN(bugprone-macro-parentheses): S is a name suffix and T a type, neither an expression.
#define ATTSIM_DEFINE_IGRF_SIM_C_API(S, T)                                                               \
  attsim_status attsim_igrf_sim_params_default_##S(attsim_igrf_sim_params_##S* p) {                      \
    return igrf_params_default<T>(p);                                                                    \
  }                                                                                                      \
  attsim_status attsim_igrf_sim_init_##S(attsim_igrf_sim_##S* sim, const attsim_igrf_sim_params_##S* p) { \
    return igrf_init<T>(sim, p);                                                                         \
  }                                                                                                      \
  attsim_status attsim_igrf_sim_step_##S(attsim_igrf_sim_##S* sim, uint32_t n) {                         \
    return step_slot<IgrfSimSlot<T>>(sim, kIgrfSimMagic<T>, n);                                          \
  }                                                                                                      \
  attsim_status attsim_igrf_sim_get_quaternion_##S(const attsim_igrf_sim_##S* sim, T q_OB[4]) {          \
    return igrf_read<T>(sim, q_OB, quaternion_into<T>(q_OB));                                           \
  }                                                                                                      \
  attsim_status attsim_igrf_sim_get_rate_##S(const attsim_igrf_sim_##S* sim, T omega_BN_B[3]) {          \
    return igrf_read<T>(sim, omega_BN_B, rate_into<T>(omega_BN_B));                                     \
  }                                                                                                      \
  attsim_status attsim_igrf_sim_get_time_##S(const attsim_igrf_sim_##S* sim, T* t) {                     \
    return igrf_read<T>(sim, t, time_into<T>(t));                                                       \
  }                                                                                                      \
  attsim_status attsim_igrf_sim_get_field_body_##S(const attsim_igrf_sim_##S* sim, T B_B[3]) {                \
    return igrf_read<T>(sim, B_B, [&](const IgrfSim<T>& m) { return finite_out<T>(m.field_body(), B_B); }); \
  }

ATTSIM_DEFINE_IGRF_SIM_C_API(f, float)
ATTSIM_DEFINE_IGRF_SIM_C_API(d, double)
#undef ATTSIM_DEFINE_IGRF_SIM_C_API
// NOLINTEND(bugprone-macro-parentheses)

}  // extern "C"
