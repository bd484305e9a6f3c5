// rod_loop.hpp — a hysteresis rod driven through a prescribed field H(t) = H0 sin(2π t), alone.
//
// The area of the loop it traces, ∮ H dB [J/m³], is the energy the rod dissipates per cycle per unit volume; the
// spin-down of a body with rods and the published loop areas are stated in it. Integrated with the
// reference's RKF7(8) in long double, each quarter cycle on its own so that no step straddles a
// reversal of Ḣ (the kink of the rod's right-hand side).
#pragma once

#include "reference/reference_dissipation.hpp"
#include "reference/reference_propagator.hpp"

namespace attsim::host::reference {

/// The loop area ∮ H dB = −∮ B dH [J/m³] (dissipated per unit volume) over cycle number `cycles` (the earlier cycles let the loop settle) of the rod driven by
/// H = H0 sin(2π t) [A/m], starting at H = 0 on the ascending limb; tolerance per step as in
/// ReferenceOptions.
Real steady_loop_area(const ReferenceRod<Real>& rod, Real H0, int cycles, Real tolerance = 1e-15L);

}  // namespace attsim::host::reference
