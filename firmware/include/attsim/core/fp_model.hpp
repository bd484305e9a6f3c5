// attsim/core/fp_model.hpp — the floating-point model the firmware is written for: IEEE-754, each
// operation rounded as written.
//
// Two things in the firmware depend on it, and a compiler flag can silently delete either:
//   - the finiteness guards (core/finite.hpp, Simulator::step): under -ffinite-math-only (part of
//     -ffast-math) the compiler assumes no NaN or infinity exists and folds every check to "finite";
//   - the compensated state update (integrators/compensated_sum.hpp): under -ffast-math the compiler
//     may reassociate y − ((x + y) − x) to zero, which reduces float to plain summation.
// So the headers refuse both flags. Contraction into fused multiply-adds (-ffp-contract) is pinned by
// the firmware's CMake target for every translation unit that uses it (docs/integration.md).
#pragma once

#if defined(__FAST_MATH__)
#error "attsim: the firmware must not be compiled with -ffast-math (it deletes the finiteness guards and folds the compensated state update away); see docs/integration.md"
#endif
#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
#error "attsim: the firmware must not be compiled with -ffinite-math-only (it deletes the finiteness guards); see docs/integration.md"
#endif
