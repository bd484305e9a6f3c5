// map_command.cpp — `attsim map [-o map.png]`: paper 2's Fig. 4 recomputed.
//
// The number of equilibria of the axisymmetric satellite with drag over the (m, n) plane, each cell by the
// numeric finder (host/equilibria/maps.hpp); the CSV beside the PNG (same name, .csv); both astroids drawn.
#include "equilibria/cli/map_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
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

void run_map(const MapOptions& o) {
  equilibria::CountMapOptions mo;
  mo.m_cells = mo.n_cells = o.resolution;
  mo.m_min = o.m_range[0], mo.m_max = o.m_range[1];
  mo.n_min = o.n_range[0], mo.n_max = o.n_range[1];
  if (o.resolution < 1 || o.resolution > 2000) fail("map", "--resolution must lie in [1, 2000]");
  const std::filesystem::path png(o.png);
  if (png.extension() != ".png") fail("map", "-o must name a .png file (the CSV is written beside it)");
  const std::string csv = std::filesystem::path(png).replace_extension(".csv").string();
  std::vector<equilibria::CountCell> cells;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    cells = equilibria::count_map(mo);
  } catch (const equilibria::EquilibriaError& e) {
    fail("map", e.what());
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (png.has_parent_path()) make_output_dir_or_fail("map", png.parent_path().string());
  const std::string body = equilibria::count_map_csv(cells);
  write_file_or_fail("map", csv, [&](std::FILE* f) { std::fputs(body.c_str(), f); });

  std::map<int, int> histogram;
  int agree = 0, near = 0, unchecked = 0;
  const double cell = std::max((mo.m_max - mo.m_min) / mo.m_cells, (mo.n_max - mo.n_min) / mo.n_cells);
  for (const auto& c : cells) {
    ++histogram[c.count];
    unchecked += !c.morse_check_passed;
    // Paper 2's regions, for the summary only: 16 / 12 / 8 inside / between / outside the astroids.
    const double r = std::cbrt(c.m * c.m) + std::cbrt(c.n * c.n);
    const int paper = r < 1.0 ? 16 : (r < std::cbrt(9.0) ? 12 : 8);
    if (c.count == paper) ++agree;
    // Within a cell of an astroid the region of the cell centre is not the whole cell's.
    else if (std::fabs(r - 1.0) < 2 * cell || std::fabs(r - std::cbrt(9.0)) < 2 * cell) ++near;
  }
  std::string note;
  const bool plotted = draw_plot_if("map", o.plot, "equilibria_map.py", csv, o.png, note);
  fail_if_interrupted("map", "written: " + csv + " (no plot)");
  std::printf("attsim map: %d × %d cells, m in [%g, %g], n in [%g, %g], %.2f s\n", mo.m_cells, mo.n_cells, mo.m_min,
              mo.m_max, mo.n_min, mo.n_max, seconds);
  std::printf("cells by number of equilibria:");
  for (const auto& [k, v] : histogram) std::printf("  %d: %d", k, v);
  std::printf("\nagree with paper 2's astroid regions: %d of %zu", agree, cells.size());
  if (agree + near < static_cast<int>(cells.size()))
    std::printf(" (%d others, not next to an astroid)", static_cast<int>(cells.size()) - agree - near);
  else if (near > 0)
    std::printf(" (the %d others next to an astroid)", near);
  std::printf("\nMorse check open in %d cells\ntable: %s%s%s\n", unchecked, csv.c_str(), plotted ? ", plot: " : "",
              plotted ? o.png.c_str() : "");
  std::fflush(stdout);
  if (o.plot && !plotted) std::fprintf(stderr, "attsim map: %s\n", note.c_str());
}

}  // namespace attsim::cli
