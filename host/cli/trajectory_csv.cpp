// trajectory_csv.cpp — the trajectory CSV's header and rows.
#include "cli/trajectory_csv.hpp"

#include "attsim/core/constants.hpp"

namespace attsim::cli {

void write_trajectory_header(std::FILE* f, int rods) {
  std::fputs("t,qw,qx,qy,qz,alpha_deg,beta_deg,gamma_deg,wx,wy,wz,energy", f);
  for (int i = 1; i <= rods; ++i) std::fprintf(f, ",rod%d_B", i);
  std::fputc('\n', f);
}

void write_trajectory_row(std::FILE* f, const host::RunReport& r) {
  const int digits = r.digits;
  const double r2d = 180.0 / Constants<double>::pi;
  std::fprintf(f, "%.*g,%.*g,%.*g,%.*g,%.*g,%.*g,%.*g,%.*g,%.*g,%.*g,%.*g,", digits, r.t_s, digits, r.q_OB[0],
               digits, r.q_OB[1], digits, r.q_OB[2], digits, r.q_OB[3], digits, r.angles_rad[0] * r2d, digits,
               r.angles_rad[1] * r2d, digits, r.angles_rad[2] * r2d, digits, r.omega_BN_B[0], digits,
               r.omega_BN_B[1], digits, r.omega_BN_B[2]);
  if (r.csv_energy_defined) std::fprintf(f, "%.*g", digits, r.csv_energy_J);
  for (int i = 0; i < r.rods; ++i) std::fprintf(f, ",%.*g", digits, r.rod_B_T[static_cast<std::size_t>(i)]);
  std::fputc('\n', f);
}

}  // namespace attsim::cli
