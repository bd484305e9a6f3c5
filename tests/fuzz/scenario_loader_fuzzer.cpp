// scenario_loader_fuzzer.cpp — libFuzzer target: arbitrary bytes as a scenario file.
//
// The input is the file's text, given to attsim::host::parse_scenario. What counts as a failure (the
// process aborts and libFuzzer keeps the input):
//   - a rejection whose message is not the contract's one line: it must be
//     "<source>:<line>:<col>: TOML syntax error: ..." (no key) or "<source>[:<line>:<col>]: key '<key>': ..."
//     naming the key the result reports; any other message means an exception the loader did not expect;
//   - an accepted scenario that the firmware's own validation rejects (in double, and in float when
//     run.scalar is "float"), or whose run settings are not positive whole multiples of the step;
//   - an accepted scenario that, printed by scenario_to_toml, does not load back to the same parameters
//     and run settings;
//   - an accepted scenario on which Simulator<double>::init fails, or whose first steps end in a
//     status other than ok or non_finite_state; any crash, hang or sanitizer report.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "attsim/sim/simulator.hpp"
#include "scenario/params_cast.hpp"
#include "scenario/params_equal.hpp"
#include "scenario/scenario_loader.hpp"
#include "scenario/scenario_writer.hpp"

namespace {

using attsim::host::LoadResult;
using attsim::host::Scenario;

constexpr std::string_view kSource = "fuzz.toml";  // the source name messages must start with

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "scenario_loader_fuzzer: %s\n  %s\n", what, detail.c_str());
  std::abort();
}

#define FUZZ_CHECK(cond, what, detail) \
  do {                                 \
    if (!(cond)) fail(what, detail);   \
  } while (0)

/// True when the rest of `s` after `pos` starts with ":<digits>:<digits>".
bool position_at(const std::string& s, std::size_t& pos) {
  for (int field = 0; field < 2; ++field) {
    if (pos >= s.size() || s[pos] != ':') return false;
    const std::size_t start = ++pos;
    while (pos < s.size() && s[pos] >= '0' && s[pos] <= '9') ++pos;
    if (pos == start) return false;
  }
  return true;
}

void check_rejection(const LoadResult& r) {
  const std::string& m = r.error;
  FUZZ_CHECK(!m.empty(), "rejected without a message", m);
  FUZZ_CHECK(m.find('\n') == std::string::npos, "message is not one line", m);
  FUZZ_CHECK(m.compare(0, kSource.size(), kSource) == 0, "message does not start with the source name", m);
  std::size_t pos = kSource.size();
  const bool positioned = position_at(m, pos);
  if (r.key.empty()) {
    FUZZ_CHECK(positioned && m.compare(pos, 20, ": TOML syntax error:") == 0, "keyless message is not a syntax error",
               m);
  } else {
    if (!positioned) pos = kSource.size();  // a missing key of an absent table has no position
    const std::string expected = ": key '" + r.key + "': ";
    FUZZ_CHECK(m.compare(pos, expected.size(), expected) == 0, "message does not name the reported key", m);
  }
}

std::string describe(const Scenario& s) { return attsim::host::scenario_to_toml(s); }

/// Same parameters (== on every number: the writer promises an exact round trip) and run settings.
bool same(const Scenario& a, const Scenario& b) {
  return attsim::host::params_equal(a.params, b.params) &&
         a.run.duration == b.run.duration && a.run.output_every == b.run.output_every && a.run.scalar == b.run.scalar;
}

void check_acceptance(const Scenario& s) {
  FUZZ_CHECK(attsim::validate(s.params) == attsim::Status::ok, "accepted parameters fail the firmware's validation",
             describe(s));
  if (s.run.scalar == attsim::host::Scalar::float32)
    FUZZ_CHECK(attsim::validate(attsim::host::params_cast<float>(s.params)) == attsim::Status::ok,
               "accepted float scenario fails the firmware's validation in float", describe(s));
  FUZZ_CHECK(s.run.duration > 0.0 && s.run.output_every > 0.0 && std::isfinite(s.run.duration),
             "accepted run settings are not positive and finite", describe(s));
  FUZZ_CHECK(attsim::host::total_steps(s) >= 1 && attsim::host::steps_per_output(s) >= 1,
             "accepted run has no step", describe(s));

  const std::string printed = attsim::host::scenario_to_toml(s);
  const LoadResult back = attsim::host::parse_scenario(printed, "printed.toml");
  FUZZ_CHECK(back.ok(), "printed scenario does not load back", back.error + "\n" + printed);
  FUZZ_CHECK(same(s, *back.scenario), "printed scenario loads back to different values", printed);

  attsim::Simulator<double> sim;
  FUZZ_CHECK(sim.init(s.params) == attsim::Status::ok, "accepted scenario fails Simulator::init", printed);
  const attsim::Status st = sim.step(8);
  FUZZ_CHECK(st == attsim::Status::ok || st == attsim::Status::non_finite_state, "unexpected step status",
             std::string(attsim::status_name(st)) + "\n" + printed);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const LoadResult r = attsim::host::parse_scenario(text, kSource);
  if (r.ok()) {
    FUZZ_CHECK(r.error.empty() && r.key.empty(), "accepted with an error message", r.error);
    check_acceptance(*r.scenario);
  } else {
    check_rejection(r);
  }
  return 0;
}
