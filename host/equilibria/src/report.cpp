// report.cpp — text, JSON and CSV renderings and the plot runner of report.hpp.
#include "attsim/equilibria/report.hpp"

#include <cmath>
#include <cstdio>

#include "attsim/equilibria/axisymmetric.hpp"
#include "attsim/math/angles.hpp"

namespace attsim::equilibria {
namespace {

constexpr double kDeg = 180.0 / M_PI;

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

// A JSON number (null for NaN/inf, which JSON lacks).
std::string num(double x) { return std::isfinite(x) ? fmt("%.17g", x) : std::string("null"); }

std::string json_matrix(const Eigen::Matrix3d& C) {
  std::string s = "[";
  for (int i = 0; i < 3; ++i) {
    s += (i ? ", [" : "[");
    for (int j = 0; j < 3; ++j) s += (j ? ", " : "") + num(C(i, j));
    s += "]";
  }
  return s + "]";
}

std::string json_angles(const Eigen::Vector3d& a) {
  return "[" + num(a(0) * kDeg) + ", " + num(a(1) * kDeg) + ", " + num(a(2) * kDeg) + "]";
}

}  // namespace

std::string equilibria_table(const EquilibriumSet& s, const std::vector<VerifyResult>& verify) {
  std::string t;
  char line[512];
  std::snprintf(line, sizeof line, "%zu isolated relative equilibria (%d Newton starts; Morse check %s: sum of (-1)^index = %d)\n",
                s.equilibria.size(), s.starts, s.morse_check_passed ? "passed" : "NOT passed",
                s.morse_alternating_sum);
  t += line;
  std::snprintf(line, sizeof line, "%3s %9s %9s %9s %13s %11s %5s %6s %12s %12s", "#", "pitch[deg]", "yaw[deg]",
                "roll[deg]", "V [J]", "|M| [N m]", "index", "E min", "linear", "max Re λ [1/s]");
  t += line;
  if (!verify.empty()) t += "   max dev [rad]  verify";
  t += "\n";
  for (std::size_t i = 0; i < s.equilibria.size(); ++i) {
    const Equilibrium& e = s.equilibria[i];
    std::snprintf(line, sizeof line, "%3zu %9.3f %9.3f %9.3f %13.6e %11.3e %5d %6s %12s %12.3e", i + 1,
                  e.angles(0) * kDeg, e.angles(1) * kDeg, e.angles(2) * kDeg, e.potential, e.residual_torque,
                  e.morse_index, e.energy_minimum ? "yes" : "no", to_string(e.linear.stability), e.linear.max_real_part);
    t += line;
    if (i < verify.size()) {
      std::snprintf(line, sizeof line, "   %13.3e  %s", verify[i].max_deviation, to_string(verify[i].verdict));
      t += line;
    }
    t += "\n";
  }
  if (!s.degenerate.empty()) {
    std::snprintf(line, sizeof line, "degenerate: %zu non-isolated famil%s of critical points (not counted above):\n",
                  s.degenerate.size(), s.degenerate.size() == 1 ? "y" : "ies");
    t += line;
    for (const DegenerateSet& d : s.degenerate) {
      const attsim::Mat3<double> C = d.C_OB;
      const attsim::Vec3<double> a = attsim::angles_from_dcm<double>(C);
      std::snprintf(line, sizeof line, "  dimension %d%s, through pitch %.3f yaw %.3f roll %.3f deg\n", d.dimension,
                    d.dimension == 1 ? (d.closed_curve ? " (closed curve)" : " (curve)") : "", a(0) * kDeg,
                    a(1) * kDeg, a(2) * kDeg);
      t += line;
    }
  }
  return t;
}

std::string equilibria_json(const EquilibriumSet& s, const std::vector<VerifyResult>& verify) {
  std::string j = "{\"equilibria\": [";
  for (std::size_t i = 0; i < s.equilibria.size(); ++i) {
    const Equilibrium& e = s.equilibria[i];
    j += (i ? ",\n  {" : "\n  {");
    j += "\"angles_deg\": " + json_angles(e.angles);
    j += ", \"C_OB\": " + json_matrix(e.C_OB);
    j += ", \"residual_torque\": " + num(e.residual_torque);
    j += std::string(", \"energy_minimum\": ") + (e.energy_minimum ? "true" : "false");
    j += std::string(", \"linear_stability\": \"") + to_string(e.linear.stability) + "\"";
    j += ", \"eigenvalues\": [";
    for (std::size_t k = 0; k < e.linear.eigenvalues.size(); ++k)
      j += (k ? ", [" : "[") + num(e.linear.eigenvalues[k].real()) + ", " + num(e.linear.eigenvalues[k].imag()) + "]";
    j += "]";
    j += ", \"potential\": " + num(e.potential);
    j += ", \"morse_index\": " + std::to_string(e.morse_index);
    j += ", \"hessian_eigenvalues\": [" + num(e.hessian_eigenvalues(0)) + ", " + num(e.hessian_eigenvalues(1)) +
         ", " + num(e.hessian_eigenvalues(2)) + "]";
    if (i < verify.size()) {
      const VerifyResult& v = verify[i];
      j += ", \"verify\": {\"max_deviation_rad\": " + num(v.max_deviation) + ", \"dt\": " + num(v.dt) +
           ", \"steps\": " + std::to_string(v.steps) + ", \"predicted_growth\": " + num(v.predicted_growth) +
           ", \"verdict\": \"" + to_string(v.verdict) + "\"}";
    }
    j += "}";
  }
  j += "],\n \"degenerate\": [";
  for (std::size_t i = 0; i < s.degenerate.size(); ++i) {
    const DegenerateSet& d = s.degenerate[i];
    const attsim::Mat3<double> C = d.C_OB;
    const attsim::Vec3<double> a = attsim::angles_from_dcm<double>(C);
    j += (i ? ", {" : "{");
    j += "\"angles_deg\": " + json_angles(Eigen::Vector3d(a)) + ", \"C_OB\": " + json_matrix(d.C_OB) +
         ", \"dimension\": " + std::to_string(d.dimension) +
         ", \"closed_curve\": " + (d.closed_curve ? "true" : "false") + "}";
  }
  j += "],\n \"count\": " + std::to_string(s.equilibria.size());
  j += ", \"starts\": " + std::to_string(s.starts);
  j += ", \"morse_alternating_sum\": " + std::to_string(s.morse_alternating_sum);
  j += std::string(", \"morse_check_passed\": ") + (s.morse_check_passed ? "true" : "false") + "}\n";
  return j;
}

std::string count_map_csv(const std::vector<CountCell>& cells) {
  std::string c = "m,n,count,degenerate_sets,morse_check_passed\n";
  char line[160];
  for (const CountCell& x : cells) {
    std::snprintf(line, sizeof line, "%.10g,%.10g,%d,%d,%d\n", x.m, x.n, x.count, x.degenerate_sets,
                  x.morse_check_passed ? 1 : 0);
    c += line;
  }
  return c;
}

std::string branches_csv(double m, const std::vector<BranchPoint>& points) {
  std::string c =
      "m,n,branch,case,a11,a21,a31,energy_minimum,paper_condition,rederived_condition,linear_stability,pitch_deg,"
      "yaw_deg,roll_deg\n";
  char line[400];
  for (const BranchPoint& b : points) {
    const Equilibrium& e = b.equilibrium;
    std::snprintf(line, sizeof line, "%.10g,%.10g,%d,%d,%.15g,%.15g,%.15g,%d,%d,%d,%s,%.10g,%.10g,%.10g\n", m, b.n,
                  b.branch, b.case_id, e.C_OB(0, 0), e.C_OB(1, 0), e.C_OB(2, 0), e.energy_minimum ? 1 : 0,
                  b.paper_condition ? 1 : 0, b.rederived_condition ? 1 : 0, to_string(e.linear.stability), e.angles(0) * kDeg,
                  e.angles(1) * kDeg, e.angles(2) * kDeg);
    c += line;
  }
  return c;
}

}  // namespace attsim::equilibria
