// equilibria_command.cpp — `attsim equilibria [SCENARIO] [--json] [--verify]`.
//
// Every relative equilibrium of the scenario's satellite in the orbital frame (gravity gradient and drag
// on any circular orbit; the magnet and the shell on an equatorial one), with its stability: energy minimum
// (positive definite second variation of E) and the verdict of the linearisation. --verify runs the
// firmware's RK4 from each equilibrium perturbed by 1e-3 rad for 20 orbits and exits with status 2 when a
// run contradicts the classification.
#include "equilibria/cli/equilibria_command.hpp"

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "attsim/equilibria/error.hpp"
#include "attsim/equilibria/finder.hpp"
#include "attsim/equilibria/report.hpp"
#include "attsim/equilibria/verification.hpp"
#include "cli/cli_support.hpp"
#include "cli/interrupt.hpp"

namespace attsim::cli {
namespace {

}  // namespace

void run_equilibria(const EquilibriaOptions& o) {
  if (o.starts < 8 || o.starts > 1000000) fail("equilibria", "--starts must lie in [8, 1000000]");
  if (!(o.orbits > 0.0 && o.orbits <= 1000.0)) fail("equilibria", "--orbits must lie in (0, 1000]");
  const host::Scenario s = load_scenario_or_fail("equilibria", o.scenario);
  if (s.field.is_igrf())
    fail("equilibria", s.source + ": field.model = \"igrf\": relative equilibria need the aligned dipole, "
                                  "constant in the orbital frame (use field.model = \"dipole\")");
  if (s.passive.any())
    fail("equilibria", s.source + ": torques.hysteresis_rod / torques.eddy_current: relative equilibria are "
                                  "those of the conservative torques; the rods and eddy currents dissipate "
                                  "(remove them, or use attsim settle)");
  equilibria::FinderOptions fo;
  fo.starts = o.starts;
  fo.max_starts = std::max(fo.max_starts, 16 * o.starts);
  equilibria::EquilibriumSet set;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    set = equilibria::find_equilibria(s.params, fo);
  } catch (const equilibria::EquilibriaError& e) {
    fail("equilibria", e.what());
  }
  fail_if_interrupted("equilibria");
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

  std::vector<equilibria::VerifyResult> verify;
  int contradictions = 0;
  double verify_s = 0.0;
  if (o.verify) {
    equilibria::VerifyOptions vo;
    vo.orbits = o.orbits;
    const auto v0 = std::chrono::steady_clock::now();
    try {
      for (const auto& e : set.equilibria) {
        verify.push_back(equilibria::verify_equilibrium(s.params, e, vo));
        contradictions += verify.back().verdict == equilibria::VerifyVerdict::contradiction;
        fail_if_interrupted("equilibria");
      }
    } catch (const equilibria::EquilibriaError& e) {
      fail("equilibria", e.what());
    }
    verify_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - v0).count();
  }

  if (o.json) {
    std::fputs(equilibria::equilibria_json(set, verify).c_str(), stdout);
  } else {
    std::printf("attsim equilibria: %s — found in %.1f ms\n", s.source.c_str(), ms);
    std::fputs(equilibria::equilibria_table(set, verify).c_str(), stdout);
    if (o.verify) {
      std::printf("verify: firmware RK4 from each equilibrium perturbed by %.0e rad, %.0f orbits, %.2f s in all; "
                  "bounded/grew below/above %.2f rad\n",
                  equilibria::VerifyOptions{}.perturbation, o.orbits, verify_s, equilibria::VerifyOptions{}.bound);
    }
  }
  std::fflush(stdout);
  if (!set.morse_check_passed && set.degenerate.empty())
    std::fprintf(stderr, "attsim equilibria: warning: the Morse check did not close (sum %d): the list may be "
                 "incomplete; try more --starts\n", set.morse_alternating_sum);
  if (contradictions > 0)
    fail("equilibria", std::to_string(contradictions) + " RK4 run(s) contradict the linear classification",
         kExitOutOfTolerance);
}

}  // namespace attsim::cli
