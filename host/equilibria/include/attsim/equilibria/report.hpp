// attsim/equilibria/report.hpp — the equilibria, maps and branches as text, JSON and CSV, and their plots.
//
// JSON (`attsim equilibria --json`): {"equilibria": [{"angles_deg": [α, β, γ], "C_OB": [[row X], [row Y],
// [row Z]], "residual_torque": N m, "energy_minimum": bool, "linear_stability": "stable"|"unstable"|
// "undetermined", "eigenvalues": [[re, im] ×6] (1/s), "potential": J, "morse_index": k,
// "hessian_eigenvalues": [J/rad² ×3], "verify": {...} when run}], "degenerate": [...], "count": N, ...}.
#pragma once

#include <string>
#include <vector>

#include "attsim/equilibria/equilibrium.hpp"
#include "attsim/equilibria/maps.hpp"
#include "attsim/equilibria/verification.hpp"

namespace attsim::equilibria {

/// A human-readable table of the equilibria (with the verification column when `verify` is non-empty).
std::string equilibria_table(const EquilibriumSet& s, const std::vector<VerifyResult>& verify = {});

/// The JSON object described above (one line per equilibrium).
std::string equilibria_json(const EquilibriumSet& s, const std::vector<VerifyResult>& verify = {});

/// CSV of the count map: m, n, count, degenerate_sets, morse_check_passed.
std::string count_map_csv(const std::vector<CountCell>& cells);

/// CSV of the branches: m, n, branch, case, a11, a21, a31, energy_minimum, paper_condition,
/// rederived_condition, linear_stability, pitch_deg, yaw_deg, roll_deg.
std::string branches_csv(double m, const std::vector<BranchPoint>& points);

}  // namespace attsim::equilibria
