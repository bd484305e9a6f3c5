// attsim/attsim.hpp — optional umbrella header for applications (the library itself never includes it).
#pragma once

#include "attsim/core/status.hpp"
#include "attsim/core/types.hpp"
#include "attsim/math/angles.hpp"
#include "attsim/math/quaternion.hpp"
#include "attsim/sim/model_sets.hpp"
#include "attsim/sim/simulator.hpp"
