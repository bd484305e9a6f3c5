// verification.cpp — attsim::Simulator<double> from each perturbed equilibrium (verification.hpp).
#include "attsim/equilibria/verification.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "attsim/equilibria/error.hpp"
#include "attsim/equilibria/so3.hpp"
#include "attsim/math/quaternion.hpp"
#include "attsim/sim/simulator.hpp"

namespace attsim::equilibria {

const char* to_string(VerifyVerdict v) {
  switch (v) {
    case VerifyVerdict::bounded: return "bounded";
    case VerifyVerdict::grew: return "grew";
    case VerifyVerdict::inconclusive: return "inconclusive";
    case VerifyVerdict::contradiction: return "contradiction";
  }
  return "inconclusive";
}

VerifyResult verify_equilibrium(const attsim::SimulatorParams<double>& p0, const Equilibrium& e,
                                const VerifyOptions& o) {
  const double omega0 = p0.orbit.rate();
  const double period = 2.0 * M_PI / omega0;
  const double t_end = o.orbits * period;
  double dt = period / 1000.0;
  if (e.linear.spectral_radius > 0.0) dt = std::min(dt, 2.0 * M_PI / e.linear.spectral_radius / 100.0);
  const auto steps = static_cast<std::uint64_t>(std::ceil(t_end / dt));
  dt = t_end / static_cast<double>(steps);

  attsim::SimulatorParams<double> p = p0;
  const Eigen::Matrix3d C_start = e.C_OB * rotation_exp(o.perturbation * Eigen::Vector3d::Ones().normalized());
  const attsim::Mat3<double> Cs = C_start;
  p.q_OB = attsim::quaternion_from_dcm<double>(Cs);
  p.omega_BN_B = omega0 * C_start.row(1).transpose();  // at rest in O
  p.dt = dt;
  p.t0 = 0.0;

  attsim::Simulator<double> sim;
  const attsim::Status s = sim.init(p);
  if (s != attsim::Status::ok)
    throw EquilibriaError(std::string("verification: simulator rejected the parameters: ") + attsim::status_name(s));

  VerifyResult r;
  r.dt = dt;
  r.steps = steps;
  const std::uint64_t chunk = std::max<std::uint64_t>(1, steps / 4000);
  std::uint64_t done = 0;
  while (done < steps) {
    const std::uint64_t n = std::min(chunk, steps - done);
    const attsim::Status st = sim.step(static_cast<std::uint32_t>(n));
    if (st != attsim::Status::ok)
      throw EquilibriaError(std::string("verification: step failed: ") + attsim::status_name(st));
    done += n;
    const Eigen::Matrix3d C = sim.C_OB();
    r.max_deviation = std::max(r.max_deviation, rotation_distance(C, e.C_OB));
  }

  r.predicted_growth = std::exp(std::max(0.0, e.linear.max_real_part) * t_end);
  const bool exceeded = r.max_deviation > o.bound;
  switch (e.linear.stability) {
    case LinearStability::stable:
      r.verdict = exceeded ? VerifyVerdict::contradiction : VerifyVerdict::bounded;
      break;
    case LinearStability::unstable:
      if (exceeded)
        r.verdict = VerifyVerdict::grew;
      else
        r.verdict = (r.predicted_growth * o.perturbation > 10.0 * o.bound) ? VerifyVerdict::contradiction
                                                                            : VerifyVerdict::inconclusive;
      break;
    case LinearStability::undetermined:
      r.verdict = VerifyVerdict::inconclusive;
      break;
  }
  return r;
}

}  // namespace attsim::equilibria
