// golden_gen.cpp — host program that writes the golden vectors the targets are checked against.
//
// Usage: attsim_golden_gen OUTPUT_DIR   (writes golden_vectors_f.h and golden_vectors_d.h, prints a table)
//
// For every scenario of golden_scenarios.c it runs the firmware through the C API in float and in
// double (golden_run.c, the code the targets run) and derives the tolerances (docs/integration.md):
//   double: tol = 4 · N · ε_d · scale          N steps, ε_d = 2^-52; scale 1 for q_OB, max|ω| for ω
//   float:  tol = 2 · e_f + 4 · ε_f · scale    ε_f = 2^-23
// where e_f = max over k = 0..8 of |x_float^(k) − x_double|, x^(k) the run with its initial quaternion
// nudged by a few ulps (k = 0: not nudged). A target computes with the same IEEE operations, but its
// libm, its fused multiply-adds and Eigen's summation order round differently; such a run is one more
// float realisation like the nudged ones, each within e_f of the double run, so two of them differ by
// at most 2 e_f. The double bound assumes rounding differences that do not grow faster than linearly:
// the nudged double runs must stay within it, or this program fails. Each scenario must also be
// sensitive: switching off any one of its torques must move the double state by at least 100 × the
// float tolerance, or this program fails (a golden check that a missing or wrong torque could pass
// would be worthless).
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>

#include "golden.h"

namespace {

constexpr int kTotalSteps = GOLDEN_CHECKPOINTS * GOLDEN_STEPS_PER_CHECKPOINT;
constexpr double kMinSensitivity = 100.0;  // torque-off change / float tolerance, at least
constexpr unsigned kNudges = 16;           // nudged runs per scalar and scenario
const char* const kNames[] = GOLDEN_SCENARIO_NAMES;
const unsigned kTorques[] = GOLDEN_SCENARIO_TORQUES;

struct Scenario {
  golden_state_f f[GOLDEN_CHECKPOINTS];  // float run
  golden_state_d d[GOLDEN_CHECKPOINTS];  // double run
  golden_tolerance_f tol_f;              // derived tolerances
  golden_tolerance_d tol_d;
  double err_f_q = 0, err_f_w = 0;       // measured float error e_f (vs double, over the nudged runs)
  double spread_d_q = 0, spread_d_w = 0;  // max |x_double^(k) − x_double| over the nudged double runs
  double omega_scale = 0;                // [rad/s] max |ω| over the checkpoints
  double sensitivity = 0;                // min over torques of (torque-off change) / tol_f.q_OB
};

// max over checkpoints and components of |a − b| for the quaternion (q) or the rate (w).
template <typename A, typename B> double max_diff(const A* a, const B* b, bool rate) {
  double m = 0;
  for (int k = 0; k < GOLDEN_CHECKPOINTS; ++k) {
    for (int j = 0; j < (rate ? 3 : 4); ++j) {
      const double x = rate ? double(a[k].omega_BN_B[j]) : double(a[k].q_OB[j]);
      const double y = rate ? double(b[k].omega_BN_B[j]) : double(b[k].q_OB[j]);
      m = std::max(m, std::fabs(x - y));
    }
  }
  return m;
}

// Reports a failed C API call of scenario i; returns false.
bool fail(const char* what, int i, attsim_status s) {
  std::fprintf(stderr, "attsim_golden_gen: %s of scenario %s failed: %s\n", what, kNames[i], attsim_status_name(s));
  return false;
}

// Runs scenario i (plain, nudged, torque-off) and derives its tolerances; false on any failure.
bool compute(int i, Scenario& sc, uint32_t& digest_f, uint32_t& digest_d) {
  attsim_status s = golden_run_f(i, 0u, 0u, sc.f, &digest_f);
  if (s != ATTSIM_OK) return fail("float run", i, s);
  if ((s = golden_run_d(i, 0u, 0u, sc.d, &digest_d)) != ATTSIM_OK) return fail("double run", i, s);
  for (const golden_state_d& x : sc.d)
    for (double w : x.omega_BN_B) sc.omega_scale = std::max(sc.omega_scale, std::fabs(w));
  sc.err_f_q = max_diff(sc.f, sc.d, false);
  sc.err_f_w = max_diff(sc.f, sc.d, true);
  for (unsigned k = 1; k <= kNudges; ++k) {
    golden_state_f nf[GOLDEN_CHECKPOINTS];
    golden_state_d nd[GOLDEN_CHECKPOINTS];
    uint32_t unused = GOLDEN_DIGEST_INIT;
    if ((s = golden_run_f(i, 0u, k, nf, &unused)) != ATTSIM_OK) return fail("nudged float run", i, s);
    if ((s = golden_run_d(i, 0u, k, nd, &unused)) != ATTSIM_OK) return fail("nudged double run", i, s);
    sc.err_f_q = std::max(sc.err_f_q, max_diff(nf, sc.d, false));
    sc.err_f_w = std::max(sc.err_f_w, max_diff(nf, sc.d, true));
    sc.spread_d_q = std::max(sc.spread_d_q, max_diff(nd, sc.d, false));
    sc.spread_d_w = std::max(sc.spread_d_w, max_diff(nd, sc.d, true));
  }
  const double eps_f = FLT_EPSILON, eps_d = DBL_EPSILON;
  sc.tol_f.q_OB = float(2.0 * sc.err_f_q + 4.0 * eps_f);
  sc.tol_f.omega_BN_B = float(2.0 * sc.err_f_w + 4.0 * eps_f * sc.omega_scale);
  sc.tol_d.q_OB = 4.0 * kTotalSteps * eps_d;
  sc.tol_d.omega_BN_B = 4.0 * kTotalSteps * eps_d * sc.omega_scale;
  if (!(sc.spread_d_q <= sc.tol_d.q_OB) || !(sc.spread_d_w <= sc.tol_d.omega_BN_B)) {
    std::fprintf(stderr, "attsim_golden_gen: scenario %s: nudged double runs spread by %.3g (q) / %.3g (w), more "
                 "than the double tolerance %.3g / %.3g\n", kNames[i], sc.spread_d_q, sc.spread_d_w,
                 sc.tol_d.q_OB, sc.tol_d.omega_BN_B);
    return false;
  }

  sc.sensitivity = HUGE_VAL;
  for (unsigned bit = 1u; bit <= GOLDEN_AERO; bit <<= 1) {
    if ((kTorques[i] & bit) == 0) continue;
    golden_state_d off[GOLDEN_CHECKPOINTS];
    uint32_t unused = GOLDEN_DIGEST_INIT;
    if ((s = golden_run_d(i, bit, 0u, off, &unused)) != ATTSIM_OK) return fail("torque-off run", i, s);
    sc.sensitivity = std::min(sc.sensitivity, max_diff(sc.d, off, false) / double(sc.tol_f.q_OB));
  }
  if (!(sc.sensitivity >= kMinSensitivity)) {
    std::fprintf(stderr, "attsim_golden_gen: scenario %s: switching a torque off changes q_OB by only %.3g x "
                 "the float tolerance (need >= %.0f)\n", kNames[i], sc.sensitivity, kMinSensitivity);
    return false;
  }
  return true;
}

// Exact C literal of x (hexadecimal floating point; float ones with the f suffix).
std::string hex(double x) {
  char b[64];
  std::snprintf(b, sizeof b, "%a", x);
  return b;
}
std::string hex(float x) { return hex(double(x)) + "f"; }

// Writes one scalar's golden_vectors header through a temporary file renamed into place.
template <typename State, typename Tol>
bool write_header(const std::string& path, const char* scalar, const Scenario* sc, State Scenario::*states,
                  Tol Scenario::*tol, uint32_t digest) {
  std::FILE* f = std::fopen((path + ".tmp").c_str(), "w");
  if (f == nullptr) {
    std::fprintf(stderr, "attsim_golden_gen: cannot write %s.tmp\n", path.c_str());
    return false;
  }
  std::fprintf(f, "/* golden_vectors (%s) — written by attsim_golden_gen (tests/cross/golden_gen.cpp) on the host\n"
               " * build; do not edit. States after each checkpoint of each scenario, the tolerances derived\n"
               " * for them (docs/integration.md) and the digest of the host's own run. */\n", scalar);
  std::fprintf(f, "#define GOLDEN_HOST_DIGEST 0x%08xu\n", unsigned(digest));
  std::fprintf(f, "static const golden_state golden_expected[GOLDEN_SCENARIO_COUNT][GOLDEN_CHECKPOINTS] = {\n");
  for (int i = 0; i < GOLDEN_SCENARIO_COUNT; ++i) {
    std::fprintf(f, "  { /* %s */\n", kNames[i]);
    for (int k = 0; k < GOLDEN_CHECKPOINTS; ++k) {
      const auto& x = (sc[i].*states)[k];
      std::fprintf(f, "    {{%s, %s, %s, %s}, {%s, %s, %s}},\n", hex(x.q_OB[0]).c_str(), hex(x.q_OB[1]).c_str(),
                   hex(x.q_OB[2]).c_str(), hex(x.q_OB[3]).c_str(), hex(x.omega_BN_B[0]).c_str(),
                   hex(x.omega_BN_B[1]).c_str(), hex(x.omega_BN_B[2]).c_str());
    }
    std::fprintf(f, "  },\n");
  }
  std::fprintf(f, "};\nstatic const golden_tolerance golden_tolerances[GOLDEN_SCENARIO_COUNT] = {\n");
  for (int i = 0; i < GOLDEN_SCENARIO_COUNT; ++i) {
    const auto& t = sc[i].*tol;
    std::fprintf(f, "  {%s, %s}, /* %s */\n", hex(t.q_OB).c_str(), hex(t.omega_BN_B).c_str(), kNames[i]);
  }
  std::fprintf(f, "};\n");
  if (std::fclose(f) != 0 || std::rename((path + ".tmp").c_str(), path.c_str()) != 0) {
    std::fprintf(stderr, "attsim_golden_gen: cannot write %s\n", path.c_str());
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: attsim_golden_gen OUTPUT_DIR\n");
    return 2;
  }
  static Scenario sc[GOLDEN_SCENARIO_COUNT];
  uint32_t digest_f = GOLDEN_DIGEST_INIT, digest_d = GOLDEN_DIGEST_INIT;
  for (int i = 0; i < GOLDEN_SCENARIO_COUNT; ++i)
    if (!compute(i, sc[i], digest_f, digest_d)) return 1;

  const std::string dir = argv[1];
  if (!write_header(dir + "/golden_vectors_f.h", "float", sc, &Scenario::f, &Scenario::tol_f, digest_f) ||
      !write_header(dir + "/golden_vectors_d.h", "double", sc, &Scenario::d, &Scenario::tol_d, digest_d))
    return 1;

  std::printf("attsim golden vectors: %d scenarios x %d checkpoints x %d steps, written to %s\n",
              GOLDEN_SCENARIO_COUNT, GOLDEN_CHECKPOINTS, GOLDEN_STEPS_PER_CHECKPOINT, dir.c_str());
  std::printf("%-18s %10s %10s %10s %10s %10s %10s %10s %10s %11s\n", "scenario", "e_f(q)", "tol_f(q)",
              "spread_d(q)", "tol_d(q)", "e_f(w)", "tol_f(w)", "spread_d(w)", "tol_d(w)", "sensitivity");
  for (int i = 0; i < GOLDEN_SCENARIO_COUNT; ++i)
    std::printf("%-18s %10.3e %10.3e %10.3e %10.3e %10.3e %10.3e %10.3e %10.3e %11.3g\n", kNames[i],
                sc[i].err_f_q, double(sc[i].tol_f.q_OB), sc[i].spread_d_q, sc[i].tol_d.q_OB, sc[i].err_f_w,
                double(sc[i].tol_f.omega_BN_B), sc[i].spread_d_w, sc[i].tol_d.omega_BN_B, sc[i].sensitivity);
  std::printf("host digests: float 0x%08x, double 0x%08x\n", unsigned(digest_f), unsigned(digest_d));
  return 0;
}
