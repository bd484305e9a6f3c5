// igrf_c_api.cpp — the extern "C" API of attsim/attsim_igrf.h over attsim::Igrf<T, 13>.
//
// The opaque storage holds a magic word written by a successful init (a zeroed or never-initialised
// struct is reported as not_initialised) and the model, constructed in place. Nothing here allocates.
#include <cstdint>
#include <new>

#include "attsim/attsim_igrf.h"
#include "attsim/core/assert.hpp"
#include "attsim/field/igrf.hpp"

namespace {

constexpr std::uint32_t kMagic = 0x49475246u;  // "IGRF"

template <typename T> struct IgrfSlot {
  std::uint32_t magic;
  attsim::Igrf<T, attsim::igrf14::max_degree> model;
};

static_assert(sizeof(IgrfSlot<float>) <= sizeof(attsim_igrf_f), "attsim_igrf_f storage too small");
static_assert(sizeof(IgrfSlot<double>) <= sizeof(attsim_igrf_d), "attsim_igrf_d storage too small");
static_assert(alignof(IgrfSlot<float>) <= alignof(attsim_igrf_f), "attsim_igrf_f storage under-aligned");
static_assert(alignof(IgrfSlot<double>) <= alignof(attsim_igrf_d), "attsim_igrf_d storage under-aligned");

template <typename T, typename Storage> attsim_status init(Storage* storage, T year) {
  if (storage == nullptr) return ATTSIM_NULL_ARGUMENT;
  // The one refusal of Igrf::init, checked before the storage is touched (no model copy on the stack).
  if (!attsim::Igrf<T, attsim::igrf14::max_degree>::epoch_valid(year)) return ATTSIM_EPOCH_OUT_OF_RANGE;
  // cppcheck-suppress legacyUninitvar ; `out` is the placement new's result, initialised by it
  IgrfSlot<T>* out = new (&storage->opaque) IgrfSlot<T>{};
  [[maybe_unused]] const attsim::Status formed = out->model.init(year);
  ATTSIM_ASSERT(formed == attsim::Status::ok);  // the epoch was checked above
  out->magic = kMagic;
  return ATTSIM_OK;
}

template <typename T, typename Storage> attsim_status field(const Storage* storage, const T r_E[3], T B_E[3]) {
  if (storage == nullptr || r_E == nullptr || B_E == nullptr) return ATTSIM_NULL_ARGUMENT;
  const IgrfSlot<T>* s = reinterpret_cast<const IgrfSlot<T>*>(&storage->opaque);
  if (s->magic != kMagic) return ATTSIM_NOT_INITIALISED;
  const attsim::Vec3<T> r(r_E[0], r_E[1], r_E[2]);
  if (!attsim::all_finite(r) || !(r.squaredNorm() > T(0))) return ATTSIM_NON_FINITE_PARAMETER;
  const attsim::Vec3<T> b = s->model.earth_fixed(r);
  if (!attsim::all_finite(b)) return ATTSIM_NON_FINITE_STATE;
  for (int i = 0; i < 3; ++i) B_E[i] = b(i);
  return ATTSIM_OK;
}

}  // namespace

extern "C" {
attsim_status attsim_igrf_init_f(attsim_igrf_f* model, float decimal_year) { return init(model, decimal_year); }
attsim_status attsim_igrf_init_d(attsim_igrf_d* model, double decimal_year) { return init(model, decimal_year); }
attsim_status attsim_igrf_field_f(const attsim_igrf_f* model, const float r_E[3], float B_E[3]) {
  return field(model, r_E, B_E);
}
attsim_status attsim_igrf_field_d(const attsim_igrf_d* model, const double r_E[3], double B_E[3]) {
  return field(model, r_E, B_E);
}
}
