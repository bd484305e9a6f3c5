// status_passive.cpp — names of the passive-magnetic models' statuses (see status.cpp).
#include "attsim/core/status.hpp"

namespace attsim::detail {

namespace {
constexpr const char* kPassiveStatusName[] = {
    "zero_rod_axis",
    "non_positive_rod_volume",
    "non_positive_rod_coercivity",
    "non_positive_rod_saturation",
    "invalid_rod_remanence",
    "rod_flux_density_out_of_range",
    "too_many_rods",
    "asymmetric_eddy_tensor",
    "indefinite_eddy_tensor",
};
static_assert(sizeof(kPassiveStatusName) / sizeof(kPassiveStatusName[0]) ==
                  static_cast<unsigned>(status_count - first_passive_status),
              "every passive-magnetic Status needs a name");
}  // namespace

const char* passive_status_name(Status s) noexcept {
  const int i = static_cast<int>(s) - first_passive_status;
  return i >= 0 && i < status_count - first_passive_status ? kPassiveStatusName[i] : "unknown";
}

void link_passive_status_names() noexcept {}

}  // namespace attsim::detail
