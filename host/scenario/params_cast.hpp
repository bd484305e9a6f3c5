// params_cast.hpp — simulator parameters converted between scalars (a float run of a double scenario).
//
// Every field is rounded once from the source scalar; nothing is recomputed, so a float run sees the
// nearest floats to the scenario's double values. A finite value beyond the target's range becomes
// ±infinity (which the firmware's validation then rejects): a plain static_cast would be undefined
// behaviour there, and GCC at -O3 does fold such a float round trip away.
#pragma once

#include <limits>
#include <type_traits>

#include "attsim/field/igrf_field.hpp"
#include "attsim/sim/param_list.h"
#include "attsim/sim/simulator_params.hpp"
#include "attsim/torques/eddy_current_damping.hpp"
#include "attsim/torques/hysteresis_rods.hpp"

namespace attsim::host {

/// x converted to To; beyond To's finite range, ±infinity.
template <typename To, typename From> To scalar_cast(From x) noexcept {
  if constexpr (std::numeric_limits<To>::max_exponent < std::numeric_limits<From>::max_exponent) {
    const From top = static_cast<From>(std::numeric_limits<To>::max());
    if (x > top) return std::numeric_limits<To>::infinity();
    if (x < -top) return -std::numeric_limits<To>::infinity();
  }
  return static_cast<To>(x);
}

/// A vector or matrix with each entry converted.
template <typename ToM, typename FromM> ToM matrix_cast(const FromM& m) {
  return m.unaryExpr(&scalar_cast<typename ToM::Scalar, typename FromM::Scalar>);
}

/// p with every number converted to To: the COPY members of attsim/sim/param_list.h, then the shell's
/// tensor (the C struct's SHELL fields are its (k, axis) form).
template <typename To, typename From> SimulatorParams<To> params_cast(const SimulatorParams<From>& p) {
  SimulatorParams<To> q;
  // One member: a switch as it is, a value or each entry of a vector rounded once.
  const auto cast_member = [](auto& to, const auto& from) {
    using M = std::decay_t<decltype(to)>;
    if constexpr (std::is_same_v<M, bool>) {
      to = from;
    } else if constexpr (std::is_floating_point_v<M>) {
      to = scalar_cast<To>(from);
    } else {
      to = matrix_cast<M>(from);
    }
  };
#define ATTSIM_CAST_IF_COPY(member) cast_member(q.member, p.member);
#define ATTSIM_CAST_IF_SHELL(member)
#define ATTSIM_CAST_FIELD(type, name, dim, via, member, key, doc) ATTSIM_CAST_IF_##via(member)
  ATTSIM_PARAM_LIST(ATTSIM_CAST_FIELD, To)
#undef ATTSIM_CAST_FIELD
#undef ATTSIM_CAST_IF_SHELL
#undef ATTSIM_CAST_IF_COPY
  q.shell.K = matrix_cast<Mat3<To>>(p.shell.K);
  return q;
}

/// Hysteresis rods with every number converted to To.
template <typename To, typename From, int N> HysteresisRods<To, N> rods_cast(const HysteresisRods<From, N>& r) {
  HysteresisRods<To, N> q;
  q.enabled = r.enabled;
  q.count = r.count;
  for (int i = 0; i < N; ++i) {
    const HysteresisRod<From>& a = r.rods[i];
    HysteresisRod<To>& b = q.rods[i];
    b.axis_B = a.axis_B.unaryExpr(&scalar_cast<To, From>);
    b.volume = scalar_cast<To>(a.volume);
    b.coercivity = scalar_cast<To>(a.coercivity);
    b.remanence = scalar_cast<To>(a.remanence);
    b.saturation = scalar_cast<To>(a.saturation);
    b.has_initial_flux_density = a.has_initial_flux_density;
    b.initial_flux_density = scalar_cast<To>(a.initial_flux_density);
  }
  return q;
}

/// Eddy-current damping with its tensor converted to To.
template <typename To, typename From> EddyCurrentDamping<To> eddy_cast(const EddyCurrentDamping<From>& e) {
  EddyCurrentDamping<To> q;
  q.enabled = e.enabled;
  q.M = e.M.unaryExpr(&scalar_cast<To, From>);
  return q;
}

/// The IGRF policy's parameters rounded once to To (the degree as it is).
template <typename To, typename From> IgrfFieldParams<To> igrf_cast(const IgrfFieldParams<From>& f) {
  IgrfFieldParams<To> o;
  o.raan = scalar_cast<To>(f.raan);
  o.epoch = scalar_cast<To>(f.epoch);
  o.era_at_epoch = scalar_cast<To>(f.era_at_epoch);
  o.max_degree = f.max_degree;
  return o;
}

}  // namespace attsim::host
