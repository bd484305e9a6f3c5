// c_api_traits.hpp — the C API of attsim/attsim.h seen through one scalar type, for generic tests.
//
// CApi<float> and CApi<double> name the parameter, storage and telemetry structs of the `_f` and `_d`
// variants and forward to their functions, so a fuzzer or a table-driven test is written once.
#pragma once

#include <cstdint>

#include "attsim/attsim.h"

namespace attsim::fuzz {

template <typename T> struct CApi;

#define ATTSIM_FUZZ_C_API_TRAITS(S, T_)                                                                    \
  template <> struct CApi<T_> {                                                                           \
    using T = T_;                                    /*!< scalar */                                        \
    using Params = attsim_params_##S;                /*!< parameter struct */                              \
    using Sim = attsim_sim_##S;                      /*!< opaque simulator storage */                      \
    using Torques = attsim_torques_##S;              /*!< per-torque telemetry */                          \
    static constexpr const char* name = #T_;         /*!< for messages */                                  \
    static attsim_status params_default(Params* p) { return attsim_params_default_##S(p); }              \
    static attsim_status init(Sim* s, const Params* p) { return attsim_init_##S(s, p); }                 \
    static attsim_status step(Sim* s, std::uint32_t n) { return attsim_step_##S(s, n); }                 \
    static attsim_status quaternion(const Sim* s, T* q) { return attsim_get_quaternion_##S(s, q); }      \
    static attsim_status rate(const Sim* s, T* w) { return attsim_get_rate_##S(s, w); }                  \
    static attsim_status angles(const Sim* s, T* a) { return attsim_get_angles_##S(s, a); }              \
    static attsim_status time(const Sim* s, T* t) { return attsim_get_time_##S(s, t); }                  \
    static attsim_status energy(const Sim* s, T* e) { return attsim_get_energy_##S(s, e); }              \
    static attsim_status torques(const Sim* s, Torques* o) { return attsim_get_torques_##S(s, o); }      \
  };

ATTSIM_FUZZ_C_API_TRAITS(f, float)
ATTSIM_FUZZ_C_API_TRAITS(d, double)

#undef ATTSIM_FUZZ_C_API_TRAITS

}  // namespace attsim::fuzz
