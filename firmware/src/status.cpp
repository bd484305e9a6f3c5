// status.cpp — names of attsim::Status (the English sentences are the host's: host/src/status_message.hpp).
// The names of the passive-magnetic models' statuses live in status_passive.cpp, which only a program
// using those models links (their validate() refers to it): status_name finds them through a weak
// reference, and a program with the standard models alone carries none of their text.
#include "attsim/core/status.hpp"

namespace attsim {

namespace {
#define ATTSIM_STATUS_NAME_(CNAME, name, message) #name,
// Indexed by the Status value, up to the passive-magnetic ones.
constexpr const char* kStatusName[] = {ATTSIM_STATUS_LIST_CORE(ATTSIM_STATUS_NAME_)};
#undef ATTSIM_STATUS_NAME_

bool in_range(Status s) noexcept {
  const int i = static_cast<int>(s);
  return i >= 0 && i < status_count;
}
}  // namespace

const char* status_name(Status s) noexcept {
  if (!in_range(s)) return "unknown";
  const int i = static_cast<int>(s);
  if (i < detail::first_passive_status) return kStatusName[i];
  return &detail::passive_status_name != nullptr ? detail::passive_status_name(s) : "unknown";
}

}  // namespace attsim
