// soak_main.cpp — `make soak`: the default satellite for 10^8 steps in float and in double.
//
// Usage: attsim_soak [--steps N] [--scalar float|double|both] [--energy-every K]
// Prints one row per scalar: steps, simulated days, wall time and ns per step (a benchmark-style
// figure, for information), the largest | |q| − 1 | against its bound (soak_run.hpp), and the drift
// of the Jacobi integral. Exit status 0 when every step succeeded, every sample was finite and
// | |q| − 1 | stayed within its bound; 1 otherwise; 2 for a bad argument.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "default_satellite.hpp"
#include "soak/soak_run.hpp"

namespace {

struct Options {
  std::uint64_t steps = 100000000;     //!< steps per scalar
  std::uint64_t energy_every = 10000;  //!< steps between samples of E
  bool run_float = true;               //!< soak the float build
  bool run_double = true;              //!< soak the double build
};

[[noreturn]] void usage_error(const char* what, const char* value) {
  std::fprintf(stderr, "attsim_soak: %s '%s' (usage: attsim_soak [--steps N] [--scalar float|double|both] "
                       "[--energy-every K])\n", what, value);
  std::exit(2);
}

std::uint64_t positive_count(const char* option, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);  // accepts 1e8
  if (end == text || *end != '\0' || !(v >= 1.0) || v > 1e15 || v != static_cast<double>(static_cast<std::uint64_t>(v)))
    usage_error(option, text);
  return static_cast<std::uint64_t>(v);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) usage_error("missing value after", argv[i]);
    const char* v = argv[++i];
    if (a == "--steps") {
      o.steps = positive_count("--steps needs a whole number >= 1, got", v);
    } else if (a == "--energy-every") {
      o.energy_every = positive_count("--energy-every needs a whole number >= 1, got", v);
    } else if (a == "--scalar") {
      const std::string s = v;
      if (s != "float" && s != "double" && s != "both") usage_error("--scalar must be float, double or both, got", v);
      o.run_float = s != "double";
      o.run_double = s != "float";
    } else {
      usage_error("unknown option", argv[i - 1]);
    }
  }
  return o;
}

template <typename T> bool soak_one(const char* name, const Options& o) {
  const attsim::SimulatorParams<T> p = attsim::host::default_satellite<T>();
  const attsim::soak::SoakResult r = attsim::soak::run_soak<T>(p, o.steps, o.energy_every);
  const long double bound = attsim::soak::q_norm_bound<T>();
  const bool ok = r.status == attsim::Status::ok && r.steps == o.steps && r.finite && r.q_norm_error_max <= bound;
  const double days = static_cast<double>(r.steps) * static_cast<double>(p.dt) / 86400.0;
  std::printf("%-6s %12llu %8.1f %9.1f %8.1f   %9.2e <= %8.2e  %11.3e %11.3e  %s\n", name,
              static_cast<unsigned long long>(r.steps), days, r.seconds,
              r.steps > 0 ? r.seconds * 1e9 / static_cast<double>(r.steps) : 0.0,
              static_cast<double>(r.q_norm_error_max), static_cast<double>(bound),
              static_cast<double>(r.energy_drift_end), static_cast<double>(r.energy_drift_max),
              ok ? "ok" : attsim::status_name(r.status));
  if (!ok && r.status == attsim::Status::ok)
    std::fprintf(stderr, "attsim_soak: %s: %s\n", name,
                 !r.finite ? "a non-finite sample" : "| |q| - 1 | beyond its bound");
  std::fflush(stdout);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  std::printf("attsim soak: default satellite (3U CubeSat, 500 km equatorial, magnet + shell + gravity gradient"
              " + drag), dt = 0.1 s,\nevery step checked, E sampled every %llu steps\n\n",
              static_cast<unsigned long long>(o.energy_every));
  std::printf("%-6s %12s %8s %9s %8s   %21s  %11s %11s  %s\n", "scalar", "steps", "days", "wall [s]", "ns/step",
              "max ||q|-1| <= bound", "E drift end", "E drift max", "status");
  bool ok = true;
  if (o.run_float) ok = soak_one<float>("float", o) && ok;
  if (o.run_double) ok = soak_one<double>("double", o) && ok;
  std::printf("\nE drift: (E - E0) / |E0| of the Jacobi integral (docs/model.md §5), a conserved quantity here.\n");
  return ok ? 0 : 1;
}
