// compare_command.cpp — `attsim compare [SCENARIO] [--json] [--tolerance RAD]`.
//
// The firmware RK4 in double and in float against the reference over the scenario, and the float
// floor (the float right-hand side with a long double state and update: how far float can get): a
// table (or one JSON object) of the error figures, out/compare.csv (errors vs time) and out/compare.png.
// Exit status 2 when the double run's max attitude error exceeds --tolerance, 1 on a bad scenario or a
// failed run (a command line the parser refuses gets the parser's own code, 100 or more), 130/143 on SIGINT/SIGTERM. Each file is written whole through a temporary of its own, so runs at
// once into one --out-dir each leave complete files (the last to finish wins, file by file); give each
// its own.
#include "cli/compare_command.hpp"

#include <cstdio>
#include <string>

#include "cli/cli_support.hpp"
#include "cli/comparison.hpp"
#include "cli/interrupt.hpp"
#include "cli/json_writer.hpp"
#include "cli/output_files.hpp"
#include "cli/plots.hpp"
#include "scenario/run_limits.hpp"
#include "status_message.hpp"

namespace attsim::cli {
namespace {

JsonObject firmware_json(const FirmwareErrors& e) {
  JsonObject o;
  o.add("status", status_name(e.status));
  o.add("max_angle_error_rad", e.max_angle_error_rad);
  o.add("rms_angle_error_rad", e.rms_angle_error_rad);
  o.add("max_rate_error_rad_s", e.max_rate_error_rad_s);
  o.add("max_quaternion_norm_error", e.max_quaternion_norm_error);
  o.add("energy_relative_drift", e.energy_relative_drift);
  o.add("wall_time_s", e.wall_time_s);
  o.add("steps", e.steps);
  return o;
}

JsonObject reference_json(const ReferenceCheck& r) {
  JsonObject o;
  o.add("method", "Boost.Odeint controlled Runge-Kutta-Fehlberg 7(8), long double, direction cosines");
  o.add("tolerance", r.tolerance);
  o.add("self_check_tolerance", r.tolerance / 100);
  o.add("self_check_angle_rad", r.self_check_angle_rad);
  o.add("self_check_rate_rad_s", r.self_check_rate_rad_s);
  o.add("max_orthonormality_error", r.max_orthonormality_error);
  o.add("energy_relative_drift", r.energy_relative_drift);
  o.add("wall_time_s", r.wall_time_s);
  o.add("self_check_wall_time_s", r.tight_wall_time_s);
  o.add("steps", static_cast<std::uint64_t>(r.steps));
  o.add("self_check_steps", static_cast<std::uint64_t>(r.tight_steps));
  return o;
}

std::string opt(const std::optional<double>& x) {
  if (!x) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2e", *x);
  return buf;
}

void print_table(const host::Scenario& s, const Comparison& c, const CompareOptions& o) {
  std::printf("attsim compare: %s — %.6g s in %llu steps of %.6g s, errors at every %.6g s\n\n", s.source.c_str(),
              s.run.duration, static_cast<unsigned long long>(host::total_steps(s)), s.params.dt, s.run.output_every);
  std::printf("%-22s %14s %14s %15s %12s %11s %9s\n", "run", "max angle", "RMS angle", "max rate err", "max ||q|-1|",
              "E drift", "wall");
  std::printf("%-22s %14s %14s %15s %12s %11s %9s\n", "", "[rad]", "[rad]", "[rad/s]", "[-]", "[-]", "[s]");
  const auto row = [](const char* name, const FirmwareErrors& e) {
    std::printf("%-22s %14.3e %14.3e %15.3e %12.1e %11s %9.3f\n", name, e.max_angle_error_rad, e.rms_angle_error_rad,
                e.max_rate_error_rad_s, e.max_quaternion_norm_error, opt(e.energy_relative_drift).c_str(), e.wall_time_s);
  };
  row("firmware RK4, double", c.double_run);
  row("firmware RK4, float", c.float_run);
  row("float floor", c.float_floor);
  const ReferenceCheck& r = c.reference;
  std::printf("%-22s %14.3e %14s %15.3e %12.1e %11s %9.3f\n", "reference self-check", r.self_check_angle_rad, "",
              r.self_check_rate_rad_s, r.max_orthonormality_error, opt(r.energy_relative_drift).c_str(),
              r.wall_time_s + r.tight_wall_time_s);
  std::printf("\nreference: RKF7(8) in long double on the direction cosines, tolerance %.0e (%zu steps), "
              "self-check at %.0e (%zu steps);\n           its \"max ||q|-1|\" column is max |C C^T - I|.\n",
              r.tolerance, r.steps, r.tolerance / 100, r.tight_steps);
  const bool pass = c.double_run.max_angle_error_rad <= o.tolerance;
  std::printf("double run %s the tolerance %.1e rad.\n", pass ? "is within" : "EXCEEDS", o.tolerance);
}

void write_outputs(const Comparison& c, const CompareOptions& o, std::string& csv, std::string& png) {
  make_output_dir_or_fail("compare", o.out_dir);
  csv = o.out_dir + "/compare.csv";
  png = o.out_dir + "/compare.png";
  write_file_or_fail("compare", csv, [&](std::FILE* f) {
    std::fputs("t,double_angle_error_rad,double_rate_error_rad_s,float_angle_error_rad,float_rate_error_rad_s,"
               "reference_self_check_rad,float_floor_angle_error_rad\n", f);
    for (std::size_t k = 0; k < c.t.size(); ++k) {
      const auto at = [k](const std::vector<double>& v) { return k < v.size() ? json_number(v[k]) : std::string(); };
      std::fprintf(f, "%.17g,%s,%s,%s,%s,%s,%s\n", c.t[k], at(c.double_run.angle_error_rad).c_str(),
                   at(c.double_run.rate_error_rad_s).c_str(), at(c.float_run.angle_error_rad).c_str(),
                   at(c.float_run.rate_error_rad_s).c_str(), at(c.reference.self_check_angle_series).c_str(),
                   at(c.float_floor.angle_error_rad).c_str());
    }
  });
}

}  // namespace

void run_compare(const CompareOptions& o) {
  if (!(o.tolerance > 0)) fail("compare", "--tolerance must be a positive angle in radians");
  if (!(o.reference_tolerance >= 1e-18 && o.reference_tolerance <= 1e-6)) {
    fail("compare", "--reference-tolerance must lie in [1e-18, 1e-6]");
  }
  const host::Scenario s = load_scenario_or_fail("compare", o.scenario);
  if (host::total_steps(s) > host::max_run_steps<float>()) {
    fail("compare", s.source + ": key 'run.duration': run.duration / run.step gives " +
                        std::to_string(host::total_steps(s)) + " steps, and compare runs the firmware in float too, "
                        "which takes at most " + host::run_limit_reason(host::Scalar::float32) +
                        "; shorten run.duration or lengthen run.step (attsim simulate runs it in double)");
  }
  reference::ReferenceOptions ro;
  ro.tolerance = static_cast<reference::Real>(o.reference_tolerance);
  const Comparison c = compare_scenario(s, ro);
  fail_if_interrupted("compare");
  // A double run that stops is a failure; a float run that stops is a result (its figures cover the
  // reports it reached, and its status says why it stopped).
  if (c.double_run.status != Status::ok) {
    fail("compare", std::string("the firmware run in double stopped: ") + host::status_message(c.double_run.status) + " (" +
                        status_name(c.double_run.status) + ")");
  }
  std::string csv, png, note;
  write_outputs(c, o, csv, png);
  const bool plotted = draw_plot_if("compare", o.plot, "plot_compare.py", csv, png, note);
  fail_if_interrupted("compare", "written: " + csv + (plotted ? " and " + png : std::string(" (no plot)")));
  const bool pass = c.double_run.max_angle_error_rad <= o.tolerance;
  if (o.json) {
    JsonObject j;
    j.add("scenario", s.source);
    j.add("duration_s", s.run.duration);
    j.add("step_s", s.params.dt);
    j.add("output_every_s", s.run.output_every);
    j.add("tolerance_rad", o.tolerance);
    j.add("pass", pass);
    j.add("double", firmware_json(c.double_run));
    j.add("float", firmware_json(c.float_run));
    j.add("float_floor", firmware_json(c.float_floor));
    j.add("reference", reference_json(c.reference));
    j.add("csv", csv);
    if (plotted) j.add("png", png);
    std::fputs(j.str().c_str(), stdout);
  } else {
    print_table(s, c, o);
    std::printf("errors vs time: %s%s%s\n", csv.c_str(), plotted ? ", plot: " : "", plotted ? png.c_str() : "");
  }
  std::fflush(stdout);
  if (o.plot && !plotted) std::fprintf(stderr, "attsim compare: %s\n", note.c_str());
  if (c.float_run.status != Status::ok) {
    std::fprintf(stderr, "attsim compare: the float run stopped after %zu of %zu reports: %s (%s)\n",
                 c.float_run.angle_error_rad.size(), c.t.size(), host::status_message(c.float_run.status),
                 status_name(c.float_run.status));
  }
  if (!pass) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "the double run's max attitude error %.3e rad exceeds the tolerance %.3e rad",
                  c.double_run.max_angle_error_rad, o.tolerance);
    fail("compare", buf, kExitOutOfTolerance);
  }
}

}  // namespace attsim::cli
