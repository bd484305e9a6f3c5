// random_attitude.hpp — reproducible random attitudes and vectors for the suites.
#pragma once

#include <cmath>
#include <cstdint>

#include "attsim/core/types.hpp"

namespace attsim::test {

/// A small deterministic generator (SplitMix64), so every run sees the same samples on every target.
class Random {
 public:
  explicit Random(std::uint64_t seed) : s_(seed) {}

  /// Uniform in [0, 1).
  double uniform() {
    std::uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
  }

  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  /// A uniformly distributed unit quaternion (Shoemake's method), scalar first.
  Vec4<double> unit_quaternion() {
    const double u1 = uniform(), u2 = 2.0 * M_PI * uniform(), u3 = 2.0 * M_PI * uniform();
    const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1);
    return Vec4<double>(b * std::cos(u3), a * std::sin(u2), a * std::cos(u2), b * std::sin(u3));
  }

  /// A vector with components uniform in [-scale, scale).
  Vec3<double> vector(double scale) { return Vec3<double>(uniform(-scale, scale), uniform(-scale, scale), uniform(-scale, scale)); }

 private:
  std::uint64_t s_;
};

}  // namespace attsim::test
