// converge_command.cpp — `attsim converge [SCENARIO] [--halvings K] [--json]`.
//
// The firmware RK4 at dt, dt/2, …, dt/2^K (K = 5 by default; dt the scenario's step) against the
// reference; the observed order per halving, out/converge.csv and a log-log out/converge.png (each
// written whole; runs at once want their own --out-dir, as for compare).
#include "cli/converge_command.hpp"

#include <cstdio>
#include <string>

#include "cli/cli_support.hpp"
#include "cli/convergence.hpp"
#include "cli/interrupt.hpp"
#include "cli/json_writer.hpp"
#include "cli/output_files.hpp"
#include "cli/plots.hpp"
#include "scenario/run_limits.hpp"
#include "status_message.hpp"

namespace attsim::cli {
namespace {

}  // namespace

void run_converge(const ConvergeOptions& o) {
  if (o.halvings < 1 || o.halvings > 12) fail("converge", "--halvings must lie in [1, 12]");
  if (!(o.reference_tolerance >= 1e-18 && o.reference_tolerance <= 1e-6)) {
    fail("converge", "--reference-tolerance must lie in [1e-18, 1e-6]");
  }
  const host::Scenario s = load_scenario_or_fail("converge", o.scenario);
  host::Scalar scalar = s.run.scalar;
  if (o.scalar == "float") scalar = host::Scalar::float32;
  if (o.scalar == "double") scalar = host::Scalar::float64;
  const double steps_last = static_cast<double>(host::total_steps(s)) * std::ldexp(1.0, o.halvings);
  if (steps_last > static_cast<double>(host::max_run_steps(scalar))) {
    fail("converge", "dt/2^" + std::to_string(o.halvings) + " needs " + json_number(steps_last) + " steps, more than a " +
                         host::scalar_name(scalar) + " run can take: " + host::run_limit_reason(scalar) +
                         "; use fewer --halvings or a shorter run.duration");
  }
  reference::ReferenceOptions ro;
  ro.tolerance = static_cast<reference::Real>(o.reference_tolerance);
  const Convergence c = converge_scenario(s, o.halvings, scalar, ro);
  fail_if_interrupted("converge");
  if (c.status != Status::ok) {
    fail("converge", "the firmware run at dt = " + json_number(c.failed_dt) + " s stopped: " +
                         host::status_message(c.status) + " (" + status_name(c.status) + ")");
  }
  make_output_dir_or_fail("converge", o.out_dir);
  const std::string csv = o.out_dir + "/converge.csv", png = o.out_dir + "/converge.png";
  write_file_or_fail("converge", csv, [&](std::FILE* f) {
    std::fputs("dt,max_angle_error_rad,max_rate_error_rad_s,roundoff_floor_rad,order,above_floor,"
               "reference_self_check_rad\n", f);
    for (std::size_t k = 0; k < c.dt.size(); ++k) {
      std::fprintf(f, "%.17g,%.17g,%.17g,%.17g,%s,%s,%.17g\n", c.dt[k], c.max_angle_error_rad[k],
                   c.max_rate_error_rad_s[k], c.roundoff_floor_rad[k],
                   k == 0 ? "" : json_number(c.order[k - 1]).c_str(),
                   k == 0 ? "" : (c.above_floor[k - 1] ? "true" : "false"), c.reference.self_check_angle_rad);
    }
  });
  std::string note;
  const bool plotted = draw_plot_if("converge", o.plot, "plot_converge.py", csv, png, note);
  fail_if_interrupted("converge", "written: " + csv + (plotted ? " and " + png : std::string(" (no plot)")));
  if (o.json) {
    JsonObject j;
    j.add("scenario", s.source);
    j.add("scalar", host::scalar_name(c.scalar));
    j.add("dt", c.dt);
    j.add("max_angle_error_rad", c.max_angle_error_rad);
    j.add("max_rate_error_rad_s", c.max_rate_error_rad_s);
    j.add("roundoff_floor_rad", c.roundoff_floor_rad);
    j.add("order", c.order);
    std::vector<double> above;
    for (bool b : c.above_floor) above.push_back(b ? 1.0 : 0.0);
    j.add("order_above_floor", above);
    j.add("wall_time_s", c.wall_time_s);
    JsonObject r;
    r.add("tolerance", c.reference.tolerance);
    r.add("self_check_angle_rad", c.reference.self_check_angle_rad);
    r.add("max_orthonormality_error", c.reference.max_orthonormality_error);
    j.add("reference", r);
    j.add("csv", csv);
    if (plotted) j.add("png", png);
    std::fputs(j.str().c_str(), stdout);
  } else {
    std::printf("attsim converge: %s — firmware RK4 in %s, %.6g s, errors at every %.6g s\n\n", s.source.c_str(),
                host::scalar_name(c.scalar), s.run.duration, s.run.output_every);
    std::printf("%14s %16s %16s %9s\n", "dt [s]", "max angle [rad]", "floor est. [rad]", "order");
    for (std::size_t k = 0; k < c.dt.size(); ++k) {
      char order[32] = "";
      if (k > 0) std::snprintf(order, sizeof order, "%.3f%s", c.order[k - 1], c.above_floor[k - 1] ? "" : " *");
      std::printf("%14.6g %16.3e %16.3e %9s\n", c.dt[k], c.max_angle_error_rad[k], c.roundoff_floor_rad[k], order);
    }
    std::printf("\n* near the round-off floor (eps * steps) or the reference self-check (%.2e rad): not an order.\n",
                c.reference.self_check_angle_rad);
    std::printf("table: %s%s%s\n", csv.c_str(), plotted ? ", plot: " : "", plotted ? png.c_str() : "");
  }
  std::fflush(stdout);
  if (o.plot && !plotted) std::fprintf(stderr, "attsim converge: %s\n", note.c_str());
}

}  // namespace attsim::cli
