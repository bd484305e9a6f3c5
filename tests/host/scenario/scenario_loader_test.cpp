// scenario_loader_test.cpp — the strict loader: what it accepts (and how it reads it), what it rejects
// (each file under bad/ names in its first line the key the message must name), and that arbitrary
// bytes give an error rather than a crash or an exception.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "attsim/core/constants.hpp"
#include "attsim/math/angles.hpp"
#include "attsim/math/quaternion.hpp"
#include "default_satellite.hpp"
#include "attsim/sim/param_list.h"
#include "scenario/params_equal.hpp"
#include "scenario/scenario_loader.hpp"
#include "scenario/scenario_writer.hpp"
#include "support/random_attitude.hpp"

#include "CppUTest/TestHarness.h"

using attsim::SimulatorParams;
using attsim::host::LoadResult;
using attsim::host::parse_scenario;
using attsim::host::scenario_to_toml;

namespace {

/// Exact equality of every parameter (-0.0 and 0.0 aside, which compare equal).
bool same_params(const SimulatorParams<double>& a, const SimulatorParams<double>& b) {
  return attsim::host::params_equal(a, b);
}

std::string default_text() { return scenario_to_toml(attsim::host::default_scenario()); }

/// The default text with one line's start `from` replaced by `to` (the whole line).
std::string with_line(const std::string& from, const std::string& to) {
  std::string s = default_text();
  const std::size_t at = s.find("\n" + from);
  CHECK_TEXT(at != std::string::npos, from.c_str());
  const std::size_t end = s.find('\n', at + 1);
  return s.substr(0, at + 1) + to + s.substr(end);
}

LoadResult load(const std::string& text) { return parse_scenario(text, "test.toml"); }

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_GROUP(ScenarioLoader){};

TEST(ScenarioLoader, ThePrintedDefaultLoadsBackToTheBuiltInDefaultExactly) {
  const LoadResult r = load(default_text());
  CHECK_TEXT(r.ok(), r.error.c_str());
  CHECK(same_params(r.scenario->params, attsim::host::default_satellite<double>()));
  DOUBLES_EQUAL(56700.0, r.scenario->run.duration, 0.0);
  DOUBLES_EQUAL(10.0, r.scenario->run.output_every, 0.0);
  CHECK(r.scenario->run.scalar == attsim::host::Scalar::float64);
  // And printing what was read gives the same text again.
  STRCMP_EQUAL(default_text().c_str(), scenario_to_toml(*r.scenario).c_str());
}

TEST(ScenarioLoader, TheDefaultIsContractOnesExample) {
  const SimulatorParams<double> p = attsim::host::default_satellite<double>();
  CHECK(p.inertia == attsim::Vec3<double>(0.03, 0.03, 0.006));
  DOUBLES_EQUAL(6378137.0 + 500e3, p.orbit.radius, 0.0);
  DOUBLES_EQUAL(0.0, p.orbit.inclination, 0.0);
  CHECK(p.magnet.enabled && p.magnet.m_B == attsim::Vec3<double>(0, 0, 0.3));
  CHECK(p.shell.enabled);
  DOUBLES_EQUAL(200.0, p.shell.K(2, 2), 1e-13);  // k ê êᵀ with ê = z
  DOUBLES_EQUAL(0.0, p.shell.K(0, 0) + p.shell.K(1, 1), 0.0);
  CHECK(p.aero.enabled && p.aero.force == 1e-6 && p.aero.r_cp_B == attsim::Vec3<double>(0.02, 0, 0));
  DOUBLES_EQUAL(0.1, p.dt, 0.0);
  // Angles (10°, 5°, −3°) and at rest in O: omega_BN_B = ω0 Ŷ_B.
  const attsim::Mat3<double> C = attsim::dcm_from_quaternion<double>(p.q_OB);
  const attsim::Vec3<double> a = attsim::angles_from_dcm<double>(C) * (180.0 / M_PI);
  DOUBLES_EQUAL(10.0, a(0), 1e-12);
  DOUBLES_EQUAL(5.0, a(1), 1e-12);
  DOUBLES_EQUAL(-3.0, a(2), 1e-12);
  const double w0 = std::sqrt(3.986004418e14 / std::pow(6878137.0, 3));
  DOUBLES_EQUAL(0.0, (p.omega_BN_B - w0 * attsim::Vec3<double>(C.row(1).transpose())).norm(), 1e-18);
}

TEST(ScenarioLoader, RadiusIsTheAltitudeAboveTheEquatorialRadius) {
  const LoadResult r = load(with_line("altitude = ", "radius = 6878137.0"));
  CHECK_TEXT(r.ok(), r.error.c_str());
  DOUBLES_EQUAL(6878137.0, r.scenario->params.orbit.radius, 0.0);
  CHECK(same_params(r.scenario->params, attsim::host::default_satellite<double>()));
}

TEST(ScenarioLoader, AQuaternionAndAnAbsoluteRateAreTakenAsGiven) {
  std::string text = with_line("angles_deg = ", "quaternion = [0.5, 0.5, -0.5, 0.5]");
  const std::size_t at = text.find("rate_rel = ");
  text = text.substr(0, at) + "rate_abs = [0.001, -0.002, 0.003]" + text.substr(text.find('\n', at));
  const LoadResult r = load(text);
  CHECK_TEXT(r.ok(), r.error.c_str());
  CHECK(r.scenario->params.q_OB == attsim::Vec4<double>(0.5, 0.5, -0.5, 0.5));
  CHECK(r.scenario->params.omega_BN_B == attsim::Vec3<double>(0.001, -0.002, 0.003));
  // It prints back in the same form and reloads to the same parameters.
  const LoadResult again = load(scenario_to_toml(*r.scenario));
  CHECK_TEXT(again.ok(), again.error.c_str());
  CHECK(same_params(again.scenario->params, r.scenario->params));
}

TEST(ScenarioLoader, ARelativeRateAddsTheOrbitalRateAlongTheOrbitNormal) {
  const LoadResult r = load(with_line("rate_rel = ", "rate_rel = [0.001, 0.0, -0.002]"));
  CHECK_TEXT(r.ok(), r.error.c_str());
  const SimulatorParams<double>& p = r.scenario->params;
  const attsim::Mat3<double> C = attsim::dcm_from_quaternion<double>(p.q_OB);
  const double w0 = std::sqrt(3.986004418e14 / std::pow(6878137.0, 3));
  const attsim::Vec3<double> expected = attsim::Vec3<double>(0.001, 0.0, -0.002) + w0 * attsim::Vec3<double>(C.row(1).transpose());
  DOUBLES_EQUAL(0.0, (p.omega_BN_B - expected).norm(), 1e-18);
}

TEST(ScenarioLoader, PermeabilityAndVolumeGiveTheShellConstant) {
  std::string text = with_line("k = ", "relative_permeability = 2001.0\nvolume = 1e-5");
  const LoadResult r = load(text);
  CHECK_TEXT(r.ok(), r.error.c_str());
  // k = (μr − 1) V / μ0 along ê = z.
  const double k = 2000.0 * 1e-5 / 1.25663706212e-6;
  DOUBLES_EQUAL(k, r.scenario->params.shell.K(2, 2), 1e-12 * k);
  const LoadResult again = load(scenario_to_toml(*r.scenario));
  CHECK_TEXT(again.ok(), again.error.c_str());
  CHECK(same_params(again.scenario->params, r.scenario->params));
}

TEST(ScenarioLoader, ASusceptibilityTensorIsTakenAsGiven) {
  std::string text = with_line("k = ", "susceptibility = [[1.0, 2.0, 0.5], [2.0, 3.0, 0.0], [0.5, 0.0, 4.0]]");
  const std::size_t at = text.find("\naxis = ");
  text = text.substr(0, at) + text.substr(text.find('\n', at + 1));
  const LoadResult r = load(text);
  CHECK_TEXT(r.ok(), r.error.c_str());
  DOUBLES_EQUAL(2.0, r.scenario->params.shell.K(0, 1), 0.0);
  DOUBLES_EQUAL(2.0, r.scenario->params.shell.K(1, 0), 0.0);
  DOUBLES_EQUAL(4.0, r.scenario->params.shell.K(2, 2), 0.0);
  const LoadResult again = load(scenario_to_toml(*r.scenario));
  CHECK_TEXT(again.ok(), again.error.c_str());
  CHECK(same_params(again.scenario->params, r.scenario->params));
}

TEST(ScenarioLoader, AbsentTorqueTablesAndEnabledFalseSwitchTorquesOff) {
  LoadResult r = load(with_line("force = ", "enabled = false\nforce = 1e-06"));
  CHECK_TEXT(r.ok(), r.error.c_str());
  CHECK(!r.scenario->params.aero.enabled);
  CHECK(r.scenario->params.magnet.enabled);
  std::string no_magnet = default_text();
  no_magnet = no_magnet.substr(0, no_magnet.find("[torques.magnet]")) + no_magnet.substr(no_magnet.find("[torques.shell]"));
  r = load(no_magnet);
  CHECK_TEXT(r.ok(), r.error.c_str());
  CHECK(!r.scenario->params.magnet.enabled);
}

TEST(ScenarioLoader, IntegersAreAcceptedWhereNumbersBelong) {
  const LoadResult r = load(with_line("altitude = ", "altitude = 500000"));
  CHECK_TEXT(r.ok(), r.error.c_str());
  DOUBLES_EQUAL(6878137.0, r.scenario->params.orbit.radius, 0.0);
}

// Every parameter of attsim/sim/param_list.h that a file sets is written by the writer and read by the
// loader: in a printed scenario whose alternatives are the list's forms (radius, quaternion, absolute
// rate, shell k + axis) and whose torques are all written (off, so each `enabled` line is there too),
// the key's line exists, and a NaN in its place is rejected naming that key. A parameter added to the
// list but not to the loader or the writer fails here.
TEST(ScenarioLoader, EveryKeyOfTheParameterListIsWrittenAndReadBack) {
  attsim::host::Scenario sc = attsim::host::default_scenario();
  sc.form.orbit_by_altitude = false;
  sc.form.orbit_value = sc.params.orbit.radius;
  sc.form.attitude = attsim::host::AttitudeForm::quaternion;
  sc.form.rate = attsim::host::RateForm::absolute;
  sc.form.rate_value = {sc.params.omega_BN_B(0), sc.params.omega_BN_B(1), sc.params.omega_BN_B(2)};
  sc.params.magnet.enabled = sc.params.shell.enabled = sc.params.aero.enabled = false;
  const std::string text = scenario_to_toml(sc);
  CHECK_TEXT(load(text).ok(), load(text).error.c_str());
#define KEY_OF(type, name, dim, via, member, key, doc) key,
  const char* const keys[] = {ATTSIM_PARAM_LIST(KEY_OF, double)};
#undef KEY_OF
  int checked = 0;
  for (const std::string key : keys) {
    if (key.empty()) continue;  // not a scenario key (t0)
    const std::size_t dot = key.rfind('.');
    const std::string table = "[" + key.substr(0, dot) + "]", leaf = key.substr(dot + 1) + " = ";
    std::size_t at = text.find("\n" + table);
    CHECK_TEXT(at != std::string::npos, key.c_str());
    const std::size_t section_end = text.find("\n[", at + 1);
    at = text.find("\n" + leaf, at);
    CHECK_TEXT(at != std::string::npos && at < section_end, (key + ": no line in the printed scenario").c_str());
    std::size_t end = text.find('\n', at + 1);
    const std::size_t comment = text.find(" #", at + 1);
    if (comment < end) end = comment;
    const LoadResult r = load(text.substr(0, at + 1) + leaf + "nan" + text.substr(end));
    CHECK_TEXT(!r.ok(), (key + ": NaN accepted").c_str());
    STRCMP_EQUAL(key.c_str(), r.key.c_str());
    ++checked;
  }
  CHECK(checked >= 19);
}

TEST(ScenarioLoader, EveryBadFileIsRejectedNamingItsKeyAndPosition) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(ATTSIM_BAD_SCENARIOS_DIR)) {
    if (entry.path().extension() != ".toml") continue;
    ++files;
    const std::string text = read_file(entry.path());
    const std::string first = text.substr(0, text.find('\n'));
    const std::string tag = "# expect-key: ";
    CHECK_TEXT(first.rfind(tag, 0) == 0, entry.path().c_str());
    const std::string key = first.substr(tag.size());
    const std::string name = entry.path().filename().string();
    const LoadResult r = parse_scenario(text, name);
    CHECK_TEXT(!r.ok(), name.c_str());
    CHECK_TEXT(r.error.find('\n') == std::string::npos, r.error.c_str());
    // "<file>:<line>:<column>: ..." for every error, the key in quotes for all but syntax errors.
    CHECK_TEXT(r.error.rfind(name + ":", 0) == 0, r.error.c_str());
    CHECK_TEXT(std::isdigit(static_cast<unsigned char>(r.error[name.size() + 1])) != 0, r.error.c_str());
    if (key == "(syntax)") {
      CHECK_TEXT(r.error.find("TOML syntax error") != std::string::npos, r.error.c_str());
      STRCMP_EQUAL("", r.key.c_str());
    } else {
      STRCMP_EQUAL_TEXT(key.c_str(), r.key.c_str(), r.error.c_str());
      CHECK_TEXT(r.error.find("'" + key + "'") != std::string::npos, r.error.c_str());
    }
  }
  CHECK(files >= 30);
}

TEST(ScenarioLoader, AMissingKeyPointsAtTheTableThatLacksIt) {
  const std::string text = default_text();
  const std::size_t at = text.find("\nduration = ");
  const LoadResult r = load(text.substr(0, at + 1) + text.substr(text.find('\n', at + 1) + 1));
  CHECK(!r.ok());
  STRCMP_EQUAL("run.duration", r.key.c_str());
  // [run] is on the line counted here.
  int line = 1;
  for (std::size_t i = 0; i < text.find("[run]"); ++i) line += text[i] == '\n';
  CHECK_TEXT(r.error.rfind("test.toml:" + std::to_string(line) + ":", 0) == 0, r.error.c_str());
}

TEST(ScenarioLoader, AFileThatCannotBeReadIsAnErrorNamingIt) {
  const LoadResult r = attsim::host::load_scenario_file("/nonexistent/attsim.toml");
  CHECK(!r.ok());
  CHECK(r.error.find("/nonexistent/attsim.toml") != std::string::npos);
}

TEST(ScenarioLoader, ArbitraryBytesGiveAnErrorNotACrash) {
  // Mutations of the default text (bytes flipped, cut, repeated): each either loads or names an error.
  attsim::test::Random rng(20240613);
  const std::string base = default_text();
  int rejected = 0;
  for (int i = 0; i < 2000; ++i) {
    std::string s = base;
    const int edits = 1 + static_cast<int>(rng.uniform() * 4);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = static_cast<std::size_t>(rng.uniform() * static_cast<double>(s.size()));
      const double what = rng.uniform();
      if (what < 0.5) {
        s[at] = static_cast<char>(static_cast<int>(rng.uniform() * 256) - 128);
      } else if (what < 0.75) {
        s.erase(at, static_cast<std::size_t>(rng.uniform() * 20));
      } else {
        s.insert(at, s.substr(at, static_cast<std::size_t>(rng.uniform() * 20)));
      }
    }
    const LoadResult r = parse_scenario(s, "mutant.toml");
    if (!r.ok()) {
      ++rejected;
      CHECK(!r.error.empty());
    } else {
      CHECK(attsim::validate(r.scenario->params) == attsim::Status::ok);
    }
  }
  CHECK(rejected > 1000);
}

TEST_GROUP(ScenarioLoaderPassive){};

TEST(ScenarioLoaderPassive, RodsEddyCurrentsAndSettleAreReadAsWrittenAndPrintBackTheSame) {
  const std::string text = default_text() +
                           "\n[settle]\nbody_axis = [1.0, 0.0, 0.0]\ntarget = [0.0, 1.0, 0.0]\nwindow = 600.0\n";
  std::string with_rods = text;
  const std::string rods =
      "[[torques.hysteresis_rod]]\naxis = [0.0, 2.0, 0.0]\nvolume = 3e-7\ncoercivity = 12.0\nremanence = 0.004\n"
      "saturation = 0.025\ninitial_flux_density = -0.001\n"
      "[[torques.hysteresis_rod]]\naxis = [0.0, 0.0, 1.0]\nvolume = 3e-7\ncoercivity = 1.59\nremanence = 0.35\n"
      "saturation = 0.73\n"
      "[torques.eddy_current]\ntensor = [[2.0, 0.5, 0.0], [0.5, 1.0, 0.0], [0.0, 0.0, 0.0]]\n";
  with_rods.insert(with_rods.find("\n[initial]"), "\n" + rods);
  const LoadResult r = load(with_rods);
  CHECK_TEXT(r.ok(), r.error.c_str());
  const auto& p = r.scenario->passive;
  LONGS_EQUAL(2, p.rods.count);
  CHECK(p.rods.enabled);
  DOUBLES_EQUAL(2.0, p.rods.rods[0].axis_B(1), 0);
  CHECK(p.rods.rods[0].has_initial_flux_density);
  DOUBLES_EQUAL(-0.001, p.rods.rods[0].initial_flux_density, 0);
  CHECK(!p.rods.rods[1].has_initial_flux_density);
  DOUBLES_EQUAL(0.73, p.rods.rods[1].saturation, 0);
  CHECK(p.eddy.enabled);
  DOUBLES_EQUAL(0.5, p.eddy.M(1, 0), 0);
  CHECK(!r.scenario->settle.target_is_field);
  DOUBLES_EQUAL(600.0, r.scenario->settle.window_s, 0);
  const std::string printed = scenario_to_toml(*r.scenario);
  const LoadResult again = load(printed);
  CHECK_TEXT(again.ok(), again.error.c_str());
  STRCMP_EQUAL(printed.c_str(), scenario_to_toml(*again.scenario).c_str());
}

TEST(ScenarioLoaderPassive, ATooCoarseStepForTheRodsNamesRunStepAndTheStepItSuggestsLoads) {
  const std::string text = read_file(std::filesystem::path(ATTSIM_BAD_SCENARIOS_DIR) / "rod_step_too_coarse.toml");
  const LoadResult r = load(text);
  CHECK(!r.ok());
  STRCMP_EQUAL("run.step", r.key.c_str());
  const std::size_t at = r.error.find("use a step of at most ");
  CHECK_TEXT(at != std::string::npos, r.error.c_str());
  const double suggested = std::stod(r.error.substr(at + 22));
  CHECK(suggested > 0 && suggested < 5.0);
  // That step, rounded down to a divisor of output_every = 10 s, passes the check.
  const char* steps[] = {"2.0", "1.0", "0.5", "0.25", "0.2", "0.1", "0.05"};
  const char* step = "0.01";
  for (const char* c : steps) {
    if (std::stod(c) <= suggested) {
      step = c;
      break;
    }
  }
  std::string fixed = text;
  fixed.replace(fixed.find("step = 5.0"), 10, std::string("step = ") + step);
  const LoadResult ok = load(fixed);
  CHECK_TEXT(ok.ok(), ok.error.c_str());
}

TEST(ScenarioLoaderPassive, ARodRefusedInFloatIsNamedAtItsOwnLineNotTheLastRods) {
  // Two rods; the first one's volume is finite in double but its moment coefficient V/μ0 overflows float.
  std::string text = read_file(std::filesystem::path(ATTSIM_BAD_SCENARIOS_DIR) / "rod_volume_overflows_float.toml");
  const std::string second =
      "[[torques.hysteresis_rod]]\naxis = [0.0, 0.0, 1.0]\nvolume = 3e-7\ncoercivity = 12.0\nremanence = 0.004\n"
      "saturation = 0.025\n";
  text.insert(text.find("\n[initial]") + 1, second + "\n");
  int line = 1;
  for (std::size_t i = 0; i < text.find("volume = 1e33"); ++i) line += text[i] == '\n';
  const LoadResult r = load(text);
  CHECK(!r.ok());
  STRCMP_EQUAL("torques.hysteresis_rod.volume", r.key.c_str());
  CHECK_TEXT(r.error.rfind("test.toml:" + std::to_string(line) + ":", 0) == 0, r.error.c_str());
  CHECK_TEXT(r.error.find("rod 1: ") != std::string::npos, r.error.c_str());
}

TEST_GROUP(ScenarioLoaderIgrf){};

namespace {
std::string igrf_text(const std::string& epoch, const std::string& field_extra = "") {
  std::string s = default_text();
  s.insert(s.find("\n[field]"), "\nraan_deg = 75.0");
  s.insert(s.find("\n[torques]"), "model = \"igrf\"\n" + field_extra);
  s += "epoch = \"" + epoch + "\"\n";
  return s;
}
}  // namespace

TEST(ScenarioLoaderIgrf, RaanEpochAndEarthAngleAreReadAndThePrintedScenarioLoadsBackTheSame) {
  // J2000.0 itself: 2000-01-01 12:00 UTC, θ = 2π · 0.7790572732640 (IERS 2010 eq. 5.15 at D = 0).
  const LoadResult r = load(igrf_text("2000-01-01T12:00:00Z", "degree = 8\n"));
  CHECK_TEXT(r.ok(), r.error.c_str());
  const auto& g = r.scenario->field;
  CHECK(g.is_igrf());
  LONGS_EQUAL(8, g.degree);
  LONGS_EQUAL(8, g.igrf.max_degree);
  DOUBLES_EQUAL(75.0 * M_PI / 180.0, g.igrf.raan, 1e-15);
  DOUBLES_EQUAL(2000.0 + 0.5 / 366.0, g.igrf.epoch, 1e-12);  // noon of day 1 of a leap year
  DOUBLES_EQUAL(2.0 * M_PI * 0.7790572732640, g.igrf.era_at_epoch, 1e-12);
  const std::string printed = scenario_to_toml(*r.scenario);
  const LoadResult again = load(printed);
  CHECK_TEXT(again.ok(), again.error.c_str());
  STRCMP_EQUAL(printed.c_str(), scenario_to_toml(*again.scenario).c_str());
  CHECK(same_params(r.scenario->params, again.scenario->params));
  CHECK(again.scenario->field.igrf.epoch == g.igrf.epoch && again.scenario->field.igrf.era_at_epoch == g.igrf.era_at_epoch &&
        again.scenario->field.igrf.raan == g.igrf.raan && again.scenario->field.degree == 8);
}

TEST(ScenarioLoaderIgrf, TheEarthAngleAdvancesOneSiderealTurnPerSiderealDay) {
  // Six hours later the ERA has grown by 2π · 1.00273781191135448 / 4 (mod 2π).
  const LoadResult a = load(igrf_text("2026-03-20T00:00:00Z")), b = load(igrf_text("2026-03-20T06:00:00"));
  CHECK_TEXT(a.ok() && b.ok(), (a.error + b.error).c_str());
  const double d = std::remainder(b.scenario->field.igrf.era_at_epoch - a.scenario->field.igrf.era_at_epoch -
                                      2.0 * M_PI * 1.00273781191135448 / 4.0, 2.0 * M_PI);
  DOUBLES_EQUAL(0.0, d, 1e-10);
  LONGS_EQUAL(13, a.scenario->field.igrf.max_degree);  // degree absent: all 13
}

TEST(ScenarioLoaderIgrf, TheDipoleDefaultPrintsNoneOfTheNewKeys) {
  const std::string text = default_text();
  CHECK(text.find("raan_deg") == std::string::npos);
  CHECK(text.find("model") == std::string::npos);
  CHECK(text.find("epoch") == std::string::npos);
  CHECK(!load(text).scenario->field.is_igrf());
}
