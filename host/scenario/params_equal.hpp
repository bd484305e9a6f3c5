// params_equal.hpp — exact equality of two parameter sets, member by member (== on every number, so
// -0.0 and 0.0 compare equal and NaN never does), for round-trip checks of the scenario writer.
#pragma once

#include "attsim/sim/param_list.h"
#include "attsim/sim/simulator_params.hpp"

namespace attsim::host {

/// True when every member of attsim/sim/param_list.h, and the shell's tensor, are equal.
template <typename T> bool params_equal(const SimulatorParams<T>& a, const SimulatorParams<T>& b) {
  bool same = a.shell.K == b.shell.K;
#define ATTSIM_EQUAL_FIELD(type, name, dim, via, member, key, doc) same = same && a.member == b.member;
  ATTSIM_PARAM_LIST(ATTSIM_EQUAL_FIELD, T)
#undef ATTSIM_EQUAL_FIELD
  return same;
}

}  // namespace attsim::host
