// status_message.hpp — English descriptions of attsim::Status for the host tools' error lines.
//
// The firmware carries only the names (attsim::status_name); the sentences, written beside each code in
// attsim/core/status_list.h, are expanded here, on the host, so that they cost no flash on board.
#pragma once

#include "attsim/core/status.hpp"

namespace attsim::host {

/// A one-line English description of s; "unknown status code" for a value outside the enum.
constexpr const char* status_message(Status s) noexcept {
  switch (s) {
#define ATTSIM_STATUS_MESSAGE_(CNAME, name, message) \
  case Status::name: return message;
    ATTSIM_STATUS_LIST(ATTSIM_STATUS_MESSAGE_)
#undef ATTSIM_STATUS_MESSAGE_
  }
  return "unknown status code";
}

}  // namespace attsim::host
