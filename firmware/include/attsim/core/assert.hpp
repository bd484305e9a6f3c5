// attsim/core/assert.hpp — internal-invariant assertion with a replaceable hook.
//
// ATTSIM_ASSERT is for invariants the code itself guarantees, never for input validation (inputs
// are validated and reported as Status). Without a hook it is the C library's assert: checked unless
// NDEBUG is defined. Define ATTSIM_ASSERT_HOOK(file, line, expr) before including attsim headers (or on
// the command line) to route failures to the flight software's own fault handler; the condition is then
// checked in every build, and Eigen's own checks (eigen_assert, active unless NDEBUG or EIGEN_NO_DEBUG)
// go to the same hook when an attsim header is included before any Eigen header (core/types.hpp).
#pragma once

#if defined(ATTSIM_ASSERT_HOOK)
#define ATTSIM_ASSERT(expr) ((expr) ? static_cast<void>(0) : ATTSIM_ASSERT_HOOK(__FILE__, __LINE__, #expr))
#else
#include <cassert>
#define ATTSIM_ASSERT(expr) assert(expr)
#endif
