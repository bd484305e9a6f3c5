// sampler.cpp — see sampler.hpp.
#include "campaign/sampler.hpp"

#include <cmath>

#include <Random123/philox.h>

#include "attsim/core/constants.hpp"

namespace attsim::campaign {
namespace {

constexpr double kPi = Constants<double>::pi;

/// θ − sin θ without cancellation for small θ (series to θ^9 below 0.1 rad, error < 1e-20 there).
double theta_minus_sin(double t) noexcept {
  if (t < 0.1) {
    const double t2 = t * t;
    return t * t2 * (1.0 / 6.0 - t2 * (1.0 / 120.0 - t2 * (1.0 / 5040.0 - t2 / 362880.0)));
  }
  return t - std::sin(t);
}

}  // namespace

double unit_interval(std::uint64_t w) noexcept {
  return static_cast<double>((w >> 11) + 1) * 0x1p-53;
}

std::array<double, 4> uniforms(std::uint64_t seed, std::uint64_t run, std::uint64_t dispersion,
                               std::uint64_t draw) noexcept {
  r123::Philox4x64 philox;
  const r123::Philox4x64::ctr_type counter = {{dispersion, draw, 0, 0}};
  const r123::Philox4x64::key_type key = {{seed, run}};
  const r123::Philox4x64::ctr_type words = philox(counter, key);
  return {unit_interval(words.v[0]), unit_interval(words.v[1]), unit_interval(words.v[2]),
          unit_interval(words.v[3])};
}

double uniform_between(double low, double high, double u) noexcept { return low + (high - low) * u; }

double standard_normal(double u1, double u2) noexcept {
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

std::array<double, 3> direction_in_cone(const std::array<double, 3>& axis, double cone_rad, double u1,
                                        double u2) noexcept {
  // 1 − cos θ = u1 (1 − cos c), written with sin² to keep small cones accurate.
  const double s = std::sin(0.5 * cone_rad);
  const double one_minus_cos = u1 * 2.0 * s * s;
  const double cos_t = 1.0 - one_minus_cos;
  const double sin_t = std::sqrt(std::fmax(0.0, one_minus_cos * (2.0 - one_minus_cos)));
  const double phi = 2.0 * kPi * u2;
  // An orthonormal pair (e1, e2) perpendicular to the axis: e1 from the coordinate axis least along it.
  const std::array<double, 3>& a = axis;
  const double ax = std::fabs(a[0]), ay = std::fabs(a[1]), az = std::fabs(a[2]);
  std::array<double, 3> h{0.0, 0.0, 0.0};
  h[ax <= ay && ax <= az ? 0 : (ay <= az ? 1 : 2)] = 1.0;
  const double d = h[0] * a[0] + h[1] * a[1] + h[2] * a[2];
  std::array<double, 3> e1{h[0] - d * a[0], h[1] - d * a[1], h[2] - d * a[2]};
  const double n1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
  for (double& x : e1) x /= n1;
  const std::array<double, 3> e2{a[1] * e1[2] - a[2] * e1[1], a[2] * e1[0] - a[0] * e1[2],
                                 a[0] * e1[1] - a[1] * e1[0]};
  const double c1 = sin_t * std::cos(phi), c2 = sin_t * std::sin(phi);
  return {c1 * e1[0] + c2 * e2[0] + cos_t * a[0], c1 * e1[1] + c2 * e2[1] + cos_t * a[1],
          c1 * e1[2] + c2 * e2[2] + cos_t * a[2]};
}

double rotation_angle_in_cone(double cone_rad, double u) noexcept {
  // g(θ) = θ − sin θ increases on [0, π]: bisection to the last bit (deterministic, a few µs).
  const double target = u * theta_minus_sin(cone_rad);
  double lo = 0.0, hi = cone_rad;
  for (int i = 0; i < 200 && lo < hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (theta_minus_sin(mid) < target ? lo : hi) = mid;
  }
  return hi;
}

std::array<double, 4> rotation_in_cone(double cone_rad, double u1, double u2, double u3) noexcept {
  const std::array<double, 3> n = direction_in_cone({0.0, 0.0, 1.0}, kPi, u1, u2);
  const double theta = rotation_angle_in_cone(cone_rad, u3);
  const double s = std::sin(0.5 * theta);
  return {std::cos(0.5 * theta), s * n[0], s * n[1], s * n[2]};
}

}  // namespace attsim::campaign
