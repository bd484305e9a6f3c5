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

// NOLINTNEXTLINE(bugprone-macro-parentheses): a term of the sum 0 +1 +1 …, not an expression of its own
#define ATTSIM_STATUS_COUNT_(CNAME, name, message) +1
/// Number of distinct Status values (for tables and tests).
inline constexpr int status_count = 0 ATTSIM_STATUS_LIST(ATTSIM_STATUS_COUNT_);
#undef ATTSIM_STATUS_COUNT_

/// A stable, lower-case identifier for each status, e.g. "non_positive_inertia"; "unknown" otherwise
/// (also for the passive-magnetic models' statuses in a program that does not use those models).
const char* status_name(Status s) noexcept;

namespace detail {
// NOLINTNEXTLINE(bugprone-macro-parentheses): a term of the sum 0 +1 +1 …, as above
#define ATTSIM_STATUS_COUNT_(CNAME, name, message) +1
/// The first of the passive-magnetic models' statuses (their names are in status_passive.cpp).
inline constexpr int first_passive_status = 0 ATTSIM_STATUS_LIST_CORE(ATTSIM_STATUS_COUNT_);
#undef ATTSIM_STATUS_COUNT_
/// Name of a passive-magnetic status (status_passive.cpp; weak here, so only programs that link it pay).
__attribute__((weak)) const char* passive_status_name(Status s) noexcept;
/// Called by the passive-magnetic models' validate(): links status_passive.cpp into their programs.
void link_passive_status_names() noexcept;
}  // namespace detail

}  // namespace attsim
