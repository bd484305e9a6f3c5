// hysteresis_loop.hpp — a rod's flux density driven by a prescribed field H(t) = H_m sin(2π t), and the
// area of its steady loop ∮ H dB (the energy the rod dissipates per cycle and unit volume [J/m³]).
//
// The flux density follows the firmware's state equation (HysteresisRodCoefficients::flux_rate),
// integrated here by a classical RK4 of the test's own in the time of the prescribed field; the area is
// the trapezoid sum of H dB over the last of `cycles` cycles. The loop of this model does not depend on
// the rate of H, only on its amplitude.
#pragma once

#include <cmath>

#include "attsim/torques/hysteresis_rods.hpp"

namespace attsim::test {

/// Area ∮ H dB [J/m³] of the steady loop of `rod` at field amplitude H_m [A/m].
inline double steady_loop_area(const HysteresisRod<double>& rod, double H_m, int steps_per_cycle = 20000,
                               int cycles = 3) {
  const HysteresisRodCoefficients<double> k = HysteresisRodCoefficients<double>::from(rod);
  const double w = 2.0 * M_PI;
  const auto H = [&](double t) { return H_m * std::sin(w * t); };
  const auto f = [&](double t, double B) { return k.flux_rate(B, H(t), H_m * w * std::cos(w * t)); };
  const double dt = 1.0 / steps_per_cycle;
  double B = rod.limb(0.0, true), area = 0.0;
  for (int c = 0; c < cycles; ++c) {
    area = 0.0;
    for (int i = 0; i < steps_per_cycle; ++i) {
      const double t = (c * steps_per_cycle + i) * dt;
      const double k1 = f(t, B), k2 = f(t + dt / 2, B + dt / 2 * k1), k3 = f(t + dt / 2, B + dt / 2 * k2),
                   k4 = f(t + dt, B + dt * k3);
      const double B_next = B + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      area += 0.5 * (H(t) + H(t + dt)) * (B_next - B);
      B = B_next;
    }
  }
  return area;
}

/// Area [J/m³] between the two limbs over −H_m ≤ H ≤ H_m, from ∫ atan(p x) dx = x atan(p x) − ln(1 + p²x²)/(2p):
/// (2 B_s/π) · 2 (F(H_m + H_c) − F(H_m − H_c)).
inline double limb_area(const HysteresisRod<double>& rod, double H_m) {
  const double p = std::tan(M_PI * rod.remanence / (2.0 * rod.saturation)) / rod.coercivity;
  const auto F = [&](double x) { return x * std::atan(p * x) - std::log1p(p * p * x * x) / (2.0 * p); };
  return 2.0 * rod.saturation / M_PI * 2.0 * (F(H_m + rod.coercivity) - F(H_m - rod.coercivity));
}

/// A rod with the given material (axis x, V = 1e-6 m³).
inline HysteresisRod<double> rod_of(double H_c, double B_r, double B_s) {
  HysteresisRod<double> r;
  r.axis_B = Vec3<double>(1.0, 0.0, 0.0);
  r.volume = 1e-6;
  r.coercivity = H_c;
  r.remanence = B_r;
  r.saturation = B_s;
  return r;
}

}  // namespace attsim::test
