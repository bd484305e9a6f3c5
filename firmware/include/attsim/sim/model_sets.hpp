// attsim/sim/model_sets.hpp — every model set attsim names, for a program that uses several:
// StandardModels (sim/standard_models.hpp), ClosedLoopModels (sim/closed_loop_models.hpp) and
// PassiveMagneticModels (sim/passive_magnetic_models.hpp). A program with one set includes its header
// alone. Any other set is a ModelSet of models written to dynamics/model.hpp; nothing here needs to
// change for it.
#pragma once

#include "attsim/sim/closed_loop_models.hpp"
#include "attsim/sim/passive_magnetic_models.hpp"
#include "attsim/sim/standard_models.hpp"
