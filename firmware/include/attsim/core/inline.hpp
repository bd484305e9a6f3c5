// attsim/core/inline.hpp — ATTSIM_ALWAYS_INLINE, for the few hot helpers the compiler must not outline.
//
// Used on what one right-hand-side evaluation calls once (e.g. building the TorqueContext): inlined,
// the context lives in registers instead of a stack frame that is written and read back at every RK
// stage (docs/performance.md). GCC and Clang honour the attribute; other compilers get plain inline.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define ATTSIM_ALWAYS_INLINE __attribute__((always_inline)) inline
#else
#define ATTSIM_ALWAYS_INLINE inline
#endif
