// status_passive.cpp — names of the passive-magnetic models' statuses (see status.cpp).
#include "attsim/core/status.hpp"

namespace attsim::detail {

namespace {
#define ATTSIM_STATUS_NAME_(CNAME, name, message) #name,
// Indexed by the Status value less first_passive_status.
constexpr const char* kPassiveStatusName[] = {ATTSIM_STATUS_LIST_PASSIVE(ATTSIM_STATUS_NAME_)};
#undef ATTSIM_STATUS_NAME_
}  // namespace

const char* passive_status_name(Status s) noexcept {
  const int i = static_cast<int>(s) - first_passive_status;
  return i >= 0 && i < status_count - first_passive_status ? kPassiveStatusName[i] : "unknown";
}

void link_passive_status_names() noexcept {}

}  // namespace attsim::detail
