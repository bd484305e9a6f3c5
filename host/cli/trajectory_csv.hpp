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

#include "scenario/run_report.hpp"

namespace attsim::cli {

/// The header line for a run with `rods` hysteresis rods (0 without), with its newline.
void write_trajectory_header(std::FILE* f, int rods);

/// One row: the simulator at report r.
void write_trajectory_row(std::FILE* f, const host::RunReport& r);

}  // namespace attsim::cli
