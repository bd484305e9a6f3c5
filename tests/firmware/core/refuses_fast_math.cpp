// refuses_fast_math.cpp — compiled only by the tests firmware_core_refuses_{fast_math,finite_math_only},
// with -ffast-math or -ffinite-math-only: the build must stop at core/fp_model.hpp's #error.
#include "attsim/sim/simulator.hpp"

template class attsim::Simulator<float>;
