// cli_support.cpp — see cli_support.hpp.
#include "cli/cli_support.hpp"

#include <cstdio>

#include "scenario/scenario_loader.hpp"

namespace attsim::cli {

void end_verb(int exit_code) { throw VerbExit{exit_code}; }

void fail(const std::string& verb, const std::string& reason, int exit_code) {
  std::fprintf(stderr, "attsim %s: %s\n", verb.c_str(), reason.c_str());
  std::fflush(stderr);
  end_verb(exit_code);
}

host::Scenario load_scenario_or_fail(const std::string& verb, const std::string& path) {
  if (path.empty()) return host::default_scenario();
  host::LoadResult r = host::load_scenario_file(path);
  if (!r.ok()) fail(verb, r.error);
  return *r.scenario;
}

}  // namespace attsim::cli
