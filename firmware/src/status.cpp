// status.cpp — names of attsim::Status (the English sentences are the host's: host/src/status_message.hpp).
#include "attsim/core/status.hpp"

namespace attsim {

namespace {
#define ATTSIM_STATUS_NAME_(CNAME, name, message) #name,
// Indexed by the Status value.
constexpr const char* kStatusName[] = {ATTSIM_STATUS_LIST(ATTSIM_STATUS_NAME_)};
#undef ATTSIM_STATUS_NAME_

bool in_range(Status s) noexcept {
  const int i = static_cast<int>(s);
  return i >= 0 && i < status_count;
}
}  // namespace

const char* status_name(Status s) noexcept {
  return in_range(s) ? kStatusName[static_cast<int>(s)] : "unknown";
}

}  // namespace attsim
