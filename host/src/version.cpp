// version.cpp — see version.hpp. The figures come from attsim_build_revision.h, which
// host/src/write_revision.cmake writes into the build tree (rewritten only when they change).
#include "version.hpp"

#include "attsim_build_revision.h"

namespace attsim::host {

const char* version() noexcept { return ATTSIM_VERSION; }

const char* git_revision() noexcept { return ATTSIM_GIT_REVISION; }

}  // namespace attsim::host
