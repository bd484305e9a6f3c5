// version.hpp — what a result file or a manifest records about the build that made it.
//
// The one place the host tools take their version from: the project's version (CMakeLists.txt,
// project(VERSION)) and the git revision of the tree the build was made from, `git describe --always
// --dirty` taken at every build (a "-dirty" suffix: uncommitted changes were built), or "unknown" when
// the sources are not a git checkout or git is missing.
#pragma once

namespace attsim::host {

/// The project version, e.g. "0.1.0".
const char* version() noexcept;

/// The git revision built, e.g. "4f55fd8" or "4f55fd8-dirty"; "unknown" outside a git checkout.
const char* git_revision() noexcept;

}  // namespace attsim::host
