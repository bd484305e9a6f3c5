// potential.cpp — V(C_OB) of potential.hpp from a simulator parameter set.
#include "attsim/equilibria/potential.hpp"

#include <cmath>
#include <string>

#include "attsim/core/status.hpp"
#include "attsim/equilibria/error.hpp"
#include "attsim/equilibria/so3.hpp"
#include "status_message.hpp"

namespace attsim::equilibria {

double OrbitalPotential::value(const Eigen::Matrix3d& C_OB) const {
  double v = constant;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d u = C_OB.row(i).transpose();
    v += l[static_cast<std::size_t>(i)].dot(u) + 0.5 * u.dot(S[static_cast<std::size_t>(i)] * u);
  }
  return v;
}

Eigen::Vector3d OrbitalPotential::gradient(const Eigen::Matrix3d& C_OB) const {
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const Eigen::Vector3d u = C_OB.row(i).transpose();
    g += (l[k] + S[k] * u).cross(u);
  }
  return g;
}

void OrbitalPotential::derivatives(const Eigen::Matrix3d& C_OB, Eigen::Vector3d& g, Eigen::Matrix3d& H) const {
  g.setZero();
  H.setZero();
  for (int i = 0; i < 3; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const Eigen::Vector3d u = C_OB.row(i).transpose();
    const Eigen::Vector3d G = l[k] + S[k] * u;
    g += G.cross(u);
    const Eigen::Matrix3d Gu = G * u.transpose();
    const Eigen::Matrix3d U = skew(u);
    H += 0.5 * (Gu + Gu.transpose()) - G.dot(u) * Eigen::Matrix3d::Identity() + U.transpose() * S[k] * U;
  }
}

OrbitalPotential make_potential(const attsim::SimulatorParams<double>& p) {
  const attsim::Status s = attsim::validate(p);
  if (s != attsim::Status::ok)
    throw EquilibriaError(std::string("invalid parameters: ") + attsim::status_name(s) + " (" +
                          attsim::host::status_message(s) + ")");
  const bool magnetic = p.magnet.enabled || p.shell.enabled;
  const attsim::DipoleField<double> field(p.field, p.orbit.radius, p.orbit.inclination);
  if (magnetic && !field.constant_in_orbit_frame())
    throw EquilibriaError("orbit.inclination = " + std::to_string(p.orbit.inclination * 180.0 / M_PI) +
                          " deg: with a magnetic torque (magnet or shell) on, relative equilibria exist only on an "
                          "equatorial orbit (inclination 0 or 180 deg), where the field is constant in the "
                          "orbital frame");

  OrbitalPotential V;
  V.inertia = p.inertia;
  V.omega0 = p.orbit.rate();
  const double w2 = V.omega0 * V.omega0;
  const Eigen::Matrix3d J = V.inertia.asDiagonal();
  for (auto& li : V.l) li.setZero();
  for (auto& Si : V.S) Si.setZero();
  // Centrifugal term: always present in the rotating frame.
  V.S[1] = -w2 * J;
  if (p.gravity_gradient.enabled) V.S[2] = 3.0 * w2 * J;
  const double b = field.orbital(0.0)(1);  // [T] B_O = b Ŷ
  if (p.magnet.enabled) V.l[1] = -b * Eigen::Vector3d(p.magnet.m_B);
  if (p.shell.enabled) V.S[1] -= b * b * Eigen::Matrix3d(p.shell.K);
  if (p.aero.enabled) V.l[0] = p.aero.force * Eigen::Vector3d(p.aero.r_cp_B);

  for (std::size_t k = 0; k < 3; ++k) {
    const double iso = V.S[k].trace() / 3.0;
    V.constant += 0.5 * iso;
    V.S[k] -= iso * Eigen::Matrix3d::Identity();
    V.scale += V.l[k].norm() + V.S[k].norm();
  }
  return V;
}

}  // namespace attsim::equilibria
