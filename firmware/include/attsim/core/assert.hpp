// attsim/core/assert.hpp — internal-invariant assertion with a replaceable hook.
//
// ATTSIM_ASSERT is for invariants the code itself guarantees, never for input validation (inputs
// are validated and reported as Status). By default a failed assertion does nothing in release
// builds. Define ATTSIM_ASSERT_HOOK(file, line, expr) before including attsim headers (or on the
// command line) to route failures to the flight software's own fault handler.
#pragma once

#if defined(ATTSIM_ASSERT_HOOK)
#define ATTSIM_ASSERT(expr) ((expr) ? static_cast<void>(0) : ATTSIM_ASSERT_HOOK(__FILE__, __LINE__, #expr))
#else
#define ATTSIM_ASSERT(expr) static_cast<void>(sizeof(expr))
#endif
