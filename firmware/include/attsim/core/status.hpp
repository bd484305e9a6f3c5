// attsim/core/status.hpp — the error codes every fallible firmware call returns.
//
// Nothing in the firmware aborts on bad input: validation and stepping return a Status, and a
// function that fails leaves its outputs and the simulator state exactly as they were. The codes, their
// names and their sentences are listed once, in attsim/core/status_list.h (which also gives the C enum
// of attsim/attsim.h); what each means is the sentence beside it there.
#pragma once

#include "attsim/core/status_list.h"

namespace attsim {

#define ATTSIM_STATUS_ENUMERATOR_(CNAME, name, message) name,
enum class Status : int { ATTSIM_STATUS_LIST(ATTSIM_STATUS_ENUMERATOR_) };
#undef ATTSIM_STATUS_ENUMERATOR_

#define ATTSIM_STATUS_COUNT_(CNAME, name, message) +1
/// Number of distinct Status values (for tables and tests).
inline constexpr int status_count = 0 ATTSIM_STATUS_LIST(ATTSIM_STATUS_COUNT_);
#undef ATTSIM_STATUS_COUNT_

/// A stable, lower-case identifier for each status, e.g. "non_positive_inertia"; "unknown" otherwise.
const char* status_name(Status s) noexcept;

}  // namespace attsim
