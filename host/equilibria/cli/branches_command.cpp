// branches_command.cpp — `attsim branches --m M [-o FILE.png]`: paper 2's Figs. 5–23 recomputed.
//
// a11 of every equilibrium of the axisymmetric satellite against n in [−6, 6] at fixed m, by the numeric
// finder; branches whose second variation is positive definite drawn dashed, and the points where
// paper 2's printed conditions (27)/(30) hold without it marked. The CSV goes beside the PNG. Prints the
// bifurcation values of n (bisection on the numeric count) and the energy-minimum branches per case.
#include "equilibria/cli/branches_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "attsim/equilibria/error.hpp"
#include "attsim/equilibria/maps.hpp"
#include "attsim/equilibria/report.hpp"
#include "cli/cli_support.hpp"
#include "cli/interrupt.hpp"
#include "cli/output_files.hpp"
#include "cli/plots.hpp"

namespace attsim::cli {
namespace {

}  // namespace

void run_branches(const BranchesOptions& o) {
  if (o.samples < 2 || o.samples > 100000) fail("branches", "--samples must lie in [2, 100000]");
  equilibria::BranchOptions bo;
  bo.m = o.m;
  bo.samples = o.samples;
  bo.n_min = o.n_range[0], bo.n_max = o.n_range[1];
  char name[64];
  std::snprintf(name, sizeof name, "out/branches_m%g.png", o.m);
  const std::filesystem::path png(o.png.empty() ? std::string(name) : o.png);
  if (png.extension() != ".png") fail("branches", "-o must name a .png file (the CSV is written beside it)");
  const std::string csv = std::filesystem::path(png).replace_extension(".csv").string();
  std::vector<equilibria::BranchPoint> pts;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    pts = equilibria::branches(bo);
  } catch (const equilibria::EquilibriaError& e) {
    fail("branches", e.what());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (png.has_parent_path()) make_output_dir_or_fail("branches", png.parent_path().string());
  const std::string body = equilibria::branches_csv(o.m, pts);
  write_file_or_fail("branches", csv, [&](std::FILE* f) { std::fputs(body.c_str(), f); });

  std::vector<equilibria::Bifurcation> folds;
  try {
    folds = equilibria::bifurcations(bo, pts);
  } catch (const equilibria::EquilibriaError& e) {
    fail("branches", e.what());
  }
  std::set<int> labels;
  // Branch labels per case and side of n = 0 with energy minima, and with the printed conditions only.
  std::set<int> minimum_labels[2][2], printed_labels[2][2];
  int minima = 0, printed_only = 0;
  for (const auto& b : pts) {
    labels.insert(b.branch);
    minima += b.equilibrium.energy_minimum;
    printed_only += b.paper_condition && !b.equilibrium.energy_minimum;
    if (b.case_id < 1) continue;
    const int c = b.case_id - 1, side = b.n > 0 ? 1 : 0;
    if (b.equilibrium.energy_minimum) minimum_labels[c][side].insert(b.branch);
    if (b.paper_condition && !b.equilibrium.energy_minimum) printed_labels[c][side].insert(b.branch);
  }
  std::string note;
  const bool plotted = draw_plot_if("branches", o.plot, "equilibria_branches.py", csv, png.string(), note);
  fail_if_interrupted("branches", "written: " + csv + " (no plot)");
  std::printf("attsim branches: m = %g, %d values of n in [%g, %g], %.2f s\n", o.m, o.samples, bo.n_min, bo.n_max,
              seconds);
  std::printf("%zu equilibria on %zu branch labels; %d energy minima; %d where paper 2's printed (27)/(30) hold "
              "but the second variation is not positive definite\n",
              pts.size(), labels.size(), minima, printed_only);
  for (int c = 0; c < 2; ++c)
    for (int side = 0; side < 2; ++side)
      if (!minimum_labels[c][side].empty() || !printed_labels[c][side].empty())
        std::printf("case %d, n %s 0: %zu equilibrium branches are energy minima; %zu more meet only the printed "
                    "(27)/(30)\n", c + 1, side ? ">" : "<", minimum_labels[c][side].size(), printed_labels[c][side].size());
  for (const auto& f : folds)
    std::printf("bifurcation at n = %+.6f: case %d loses equilibria, %d -> %d going away from n = 0\n", f.n, f.case_id,
                f.count_inner, f.count_outer);
  std::printf("table: %s%s%s\n", csv.c_str(), plotted ? ", plot: " : "", plotted ? png.string().c_str() : "");
  std::fflush(stdout);
  if (o.plot && !plotted) std::fprintf(stderr, "attsim branches: %s\n", note.c_str());
}

}  // namespace attsim::cli
