// sampler.hpp — a campaign's random draws: Philox4x64 streams (Random123) and the transforms from
// uniform numbers to the dispersions' distributions.
//
// A draw is a pure function of (seed, run, dispersion, draw): Philox4x64 is keyed by (seed, run index)
// and its counter is (dispersion index, draw index, 0, 0), so a run's values do not depend on which
// worker computes it or on what ran before. Each counter gives four 64-bit words, each turned into a
// uniform number in (0, 1] exactly (53 bits, no rounding, no fused multiply-add to differ between
// machines). The transforms (Box–Muller, directions in a cone, rotations in a cone) are written here
// rather than taken from the standard library, whose distributions differ between implementations.
// Angles in radians.
#pragma once

#include <array>
#include <cstdint>

namespace attsim::campaign {

/// Four uniform numbers in (0, 1] for (seed, run, dispersion, draw).
std::array<double, 4> uniforms(std::uint64_t seed, std::uint64_t run, std::uint64_t dispersion,
                               std::uint64_t draw) noexcept;

/// A 64-bit word as a uniform number in (0, 1]: ((w >> 11) + 1) · 2^-53, exact.
double unit_interval(std::uint64_t w) noexcept;

/// low + (high − low) u, for u in (0, 1]: uniform on (low, high].
double uniform_between(double low, double high, double u) noexcept;

/// A standard normal number from two uniforms in (0, 1] (Box–Muller: √(−2 ln u1) cos 2π u2).
double standard_normal(double u1, double u2) noexcept;

/// A unit vector uniform over the spherical cap of half-angle cone_rad around the unit vector axis
/// (cone_rad = π: the whole sphere), from two uniforms: 1 − cos θ = u1 (1 − cos cone), φ = 2π u2.
std::array<double, 3> direction_in_cone(const std::array<double, 3>& axis, double cone_rad, double u1,
                                        double u2) noexcept;

/// Rotation angle θ in [0, cone_rad] with density ∝ 1 − cos θ (the rotation angle of a rotation
/// uniform on SO(3), restricted to θ ≤ cone_rad), from one uniform: (θ − sin θ) = u (c − sin c).
double rotation_angle_in_cone(double cone_rad, double u) noexcept;

/// A rotation uniform (Haar) on SO(3) restricted to angles ≤ cone_rad (cone_rad = π: all of SO(3)),
/// as a unit quaternion [w, x, y, z]: the axis uniform on the sphere (u1, u2), the angle from u3.
std::array<double, 4> rotation_in_cone(double cone_rad, double u1, double u2, double u3) noexcept;

}  // namespace attsim::campaign
