// trajectory_csv.hpp — contract 2's trajectory CSV: the header and one row per report.
//
// Columns: t, qw, qx, qy, qz, alpha_deg, beta_deg, gamma_deg, wx, wy, wz, energy, with q = q_OB,
// w = omega_BN_B [rad/s], energy = the Jacobi integral E [J] when defined (else empty). With hysteresis
// rods or eddy currents E is not an integral and `energy` holds the conservative models' part of it; with
// rods, rod1_B … rodN_B [T] (each rod's flux density) follow `energy`. In the IGRF field (any field policy
// but the dipole) `energy` is always empty. Numbers carry the run scalar's
// round-trip precision (9 digits for float, 17 for double).
#pragma once

#include <cstdio>
#include <type_traits>

#include "attsim/core/constants.hpp"
#include "attsim/sim/model_sets.hpp"
#include "attsim/sim/simulator.hpp"
#include "scenario/scenario.hpp"

namespace attsim::cli {

/// The header line for a run with `rods` hysteresis rods (0 without), with its newline.
inline void write_trajectory_header(std::FILE* f, int rods) {
  std::fputs("t,qw,qx,qy,qz,alpha_deg,beta_deg,gamma_deg,wx,wy,wz,energy", f);
  for (int i = 1; i <= rods; ++i) std::fprintf(f, ",rod%d_B", i);
  std::fputc('\n', f);
}

/// One row of the simulator's current state (the standard or the passive-magnetic set).
template <typename Sim> void write_trajectory_row(std::FILE* f, const Sim& sim) {
  using T = typename Sim::ModelSetType::Scalar;
  const int digits = sizeof(T) == sizeof(float) ? 9 : 17;
  const double r2d = 180.0 / Constants<double>::pi;
  const Vec4<T> q = sim.q_OB();
  const Vec3<T> a = sim.angles();
  const Vec3<T> w = sim.omega_BN_B();
  std::fprintf(f, "%.*g,%.*g,%.*g,%.*g,%.*g,%.*g,%.*g,%.*g,%.*g,%.*g,%.*g,", digits, double(sim.time()), digits,
               double(q(0)), digits, double(q(1)), digits, double(q(2)), digits, double(q(3)), digits,
               double(a(0)) * r2d, digits, double(a(1)) * r2d, digits, double(a(2)) * r2d, digits, double(w(0)),
               digits, double(w(1)), digits, double(w(2)));
  T e = T(0);
  // In the IGRF field (a policy other than the dipole) E is not defined: the column stays empty.
  constexpr bool energy_column = std::is_same_v<typename Sim::FieldType, DipoleField<T>>;
  if constexpr (Sim::model_state_size > 0) {
    if (energy_column && sim.conservative_energy(e) == Status::ok) std::fprintf(f, "%.*g", digits, double(e));
    using Rods = HysteresisRods<T, host::kMaxRods>;
    const T* B = sim.template state_of<Rods>();
    for (int i = 0; i < sim.models().template get<Rods>().count; ++i) std::fprintf(f, ",%.*g", digits, double(B[i]));
  } else {
    if (energy_column && sim.energy(e) == Status::ok) std::fprintf(f, "%.*g", digits, double(e));
  }
  std::fputc('\n', f);
}

}  // namespace attsim::cli
