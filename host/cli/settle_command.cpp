// settle_command.cpp — `attsim settle [SCENARIO] [--json] [-o out/settle.png]`: how long a passively
// stabilised satellite takes to settle.
//
// Runs the scenario's firmware simulator (the passive-magnetic set when it has rods or eddy currents)
// and feeds host/analysis's SettleTracker at every report: the angle between a body axis and the target
// (the local field, or a vector fixed in the orbital frame) and |omega_BO_B|. It stops as soon as the
// angle has stayed below the threshold for the window, or at the scenario's duration. The criterion is
// the analysis's default (magnet direction, field, 10°, one orbit) amended by the scenario's [settle].
// Writes settle.csv (t, angle_deg, rate_BO_rad_s, rotation_to_field_deg) and settle.png next to it (the
// angles and |omega_BO| vs time; days on the axis for runs over two days).
#include "cli/settle_command.hpp"

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "analysis/settling.hpp"
#include "attsim/core/constants.hpp"
#include "cli/cli_support.hpp"
#include "cli/firmware_run.hpp"
#include "cli/interrupt.hpp"
#include "cli/json_writer.hpp"
#include "cli/output_files.hpp"
#include "cli/plots.hpp"
#include "cli/progress_bar.hpp"
#include "status_message.hpp"

namespace attsim::cli {
namespace {

/// The criterion of s: the analysis's default, amended by [settle].
host::SettleCriterion criterion_of(const host::Scenario& s) {
  host::SettleCriterion c = host::default_settle_criterion(s.params);
  const host::SettleSettings& st = s.settle;
  if (st.has_body_axis) c.body_axis_B = st.body_axis;
  c.target_is_field = st.target_is_field;
  c.target_O = st.target_O;
  c.threshold_rad = st.threshold_deg * Constants<double>::pi / 180.0;
  if (st.has_window) c.window_s = st.window_s;
  return c;
}

/// One row of the series.
struct Row {
  double t, angle_deg, rate, rotation_deg;
};

/// [-] most reports a run may keep for its CSV (32 B each in memory, 1.6 GB at the limit).
constexpr std::uint64_t kMaxSeriesRows = 50000000;

}  // namespace

void run_settle(const SettleOptions& o) {
  if (std::filesystem::path(o.png).extension() != ".png")
    fail("settle", "-o must name a .png file (the CSV is written beside it), got '" + o.png + "'");
  const host::Scenario s = load_scenario_or_fail("settle", o.scenario);
  const std::uint64_t reports = host::total_steps(s) / host::steps_per_output(s) + 1;
  if (reports > kMaxSeriesRows) {
    fail("settle", s.source + ": run.output_every gives " + std::to_string(reports) +
                       " reports (run.duration / run.output_every), more than the " + std::to_string(kMaxSeriesRows) +
                       " the series can hold; lengthen run.output_every");
  }
  const host::SettleCriterion c = criterion_of(s);
  host::SettleTracker tracker(c);
  std::vector<Row> rows;
  rows.reserve(static_cast<std::size_t>(reports));
  const double r2d = 180.0 / Constants<double>::pi;
  const auto t0 = std::chrono::steady_clock::now();
  ProgressBar bar("settle", !o.quiet);
  const auto sink = [&](std::uint64_t k, const host::RunReport& report) {
    const double t = static_cast<double>(k) * s.run.output_every;
    const double angle = host::settle_angle_rad(c, report.C_OB, report.B_B);
    const double rate = report.rate_BO_rad_s;
    const double rotation = host::rotation_to_field_rad(report.omega_BN_B, report.B_B);
    tracker.add(t, angle, rate, rotation);
    rows.push_back({t, angle * r2d, rate, rotation * r2d});
    return !tracker.settled_for_window();
  };
  const auto progress = [&](std::uint64_t done, std::uint64_t total) { bar.update(done, total); };
  const FirmwareRunStatus r = run_firmware(s, s.run.scalar, sink, progress);
  bar.finish();
  if (r.interrupted) fail_if_interrupted("settle");
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (r.status != Status::ok) {
    fail("settle", std::string("the firmware stopped at report ") + std::to_string(r.report) + ": " +
                       host::status_message(r.status) + " (" + status_name(r.status) + ")");
  }
  const host::SettleMetrics m = tracker.metrics();
  const double simulated = rows.empty() ? 0.0 : rows.back().t;

  const std::filesystem::path png(o.png);
  const std::string dir = png.has_parent_path() ? png.parent_path().string() : std::string(".");
  const std::string csv = (png.parent_path() / (png.stem().string() + ".csv")).string();
  make_output_dir_or_fail("settle", dir);
  write_file_or_fail("settle", csv, [&](std::FILE* f) {
    std::fprintf(f, "# threshold_deg=%.17g settle_time_s=%s\n", c.threshold_rad * r2d, json_number(m.settle_time_s).c_str());
    std::fputs("t,angle_deg,rate_BO_rad_s,rotation_to_field_deg\n", f);
    for (const Row& row : rows)
      std::fprintf(f, "%.17g,%.17g,%.17g,%.17g\n", row.t, row.angle_deg, row.rate, row.rotation_deg);
  });
  std::string note;
  const bool plotted = draw_plot_if("settle", o.plot, "plot_settle.py", csv, o.png, note);
  fail_if_interrupted("settle", "written: " + csv + (plotted ? " and " + o.png : std::string(" (no plot)")));

  if (o.json) {
    JsonObject j;
    j.add("scenario", s.source);
    j.add("settled", m.settled);
    j.add("settle_time_s", m.settled ? std::optional<double>(m.settle_time_s) : std::nullopt);
    j.add("final_angle_deg", m.final_angle_deg);
    j.add("max_angle_after_settle_deg", m.settled ? std::optional<double>(m.max_angle_after_settle_deg) : std::nullopt);
    j.add("final_rate_rad_s", m.final_rate_rad_s);
    j.add("final_rotation_to_field_deg", m.final_rotation_to_field_deg);
    j.add("max_angle_deg", m.max_angle_deg);
    j.add("max_rate_rad_s", m.max_rate_rad_s);
    j.add("threshold_deg", c.threshold_rad * r2d);
    j.add("window_s", c.window_s);
    j.add("simulated_s", simulated);
    j.add("steps", static_cast<std::uint64_t>(r.report * host::steps_per_output(s)));
    j.add("wall_time_s", wall);
    j.add("csv", csv);
    if (plotted) j.add("png", o.png);
    std::fputs(j.str().c_str(), stdout);
    std::fputc('\n', stdout);
  } else {
    std::printf("attsim settle: %s — angle to %s below %.3g deg for %.6g s\n", s.source.c_str(),
                c.target_is_field ? "the local field" : "a fixed orbital vector", c.threshold_rad * r2d, c.window_s);
    if (m.settled) {
      std::printf("settled at t = %.6g s (%.3f days); max angle after that %.3f deg\n", m.settle_time_s,
                  m.settle_time_s / 86400.0, m.max_angle_after_settle_deg);
    } else {
      std::printf("not settled within %.6g s (%.3f days)\n", simulated, simulated / 86400.0);
    }
    std::printf("final angle %.3f deg, final |omega_BO| %.3e rad/s, rotation axis %.1f deg from the field line;"
                " simulated %.6g s in %.2f s wall\n",
                m.final_angle_deg, m.final_rate_rad_s, m.final_rotation_to_field_deg, simulated, wall);
    std::printf("series: %s%s%s\n", csv.c_str(), plotted ? ", plot: " : "", plotted ? o.png.c_str() : "");
  }
  std::fflush(stdout);
  if (o.plot && !plotted) std::fprintf(stderr, "attsim settle: %s\n", note.c_str());
}

}  // namespace attsim::cli
