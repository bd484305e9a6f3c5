// field_line_rotation_test.cpp — what magnetic damping cannot remove: rotation about a fixed field line.
//
// Every magnetic torque is of the form m × B (magnet, rods, eddy currents), so it is perpendicular to B:
// in a field fixed in inertial space the angular momentum along it, L_B = L·B̂, is an integral however
// much the rods and eddy currents dissipate. Damping therefore ends, at best, in the least-energy state of
// the L_B it started with. For a body with the magnet m along its axis of symmetry x (moments I_x, I_t,
// ΔI = I_t − I_x > 0) in a field B, that state is a rotation about the field line at rate Ω with the magnet
// tilted from B by θ, Euler's equations (ω × Iω = m × B with ω = Ω B̂, B̂ = (cos θ, sin θ, 0)) giving
//   Ω² ΔI cos θ = m B,          L_B = Ω (I_x cos² θ + I_t sin² θ),
// which exists for Ω > Ω_c = √(m B/ΔI); below L_crit = I_x Ω_c the least-energy state is the magnet on
// the field line, spinning about it at L_B/I_x. In that rotation B is fixed in the body: Ḣ = 0 for every
// rod and dB_B/dt = 0 for the eddy currents, so nothing damps it (docs/passive_magnetic.md).
// (invariants_test checks the L_B integral with conservative magnetic torques; here it is kept while the
// rods and eddy currents dissipate.)
#include <cmath>

#include "attsim/sim/passive_magnetic_models.hpp"
#include "attsim/sim/simulator.hpp"
#include "support/held_field.hpp"
#include "support/hysteresis_loop.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Status;
using attsim::Vec3;
using attsim::Vec4;

namespace {

using Passive = attsim::PassiveMagneticModels<double>;
constexpr double kPi = attsim::Constants<double>::pi;

const Vec3<double> kJ(0.005, 0.025, 0.025);  // [kg m^2] axisymmetric about x, ΔI = 0.02
constexpr double kMagnet = 0.3;              // [A m^2] along body x

using attsim::test::field_magnitude;

// The held field (support/held_field.hpp, B_O = (0, b0, 0) fixed in space) with the magnet on; the body
// turned about O's Z by phi [rad], so that x is 90° − phi from the field.
attsim::SimulatorParams<double> fixed_field(double phi, const Vec3<double>& omega, double dt) {
  attsim::SimulatorParams<double> p = attsim::test::held_field(kJ, omega, dt);
  p.magnet.enabled = true;
  p.magnet.m_B = Vec3<double>(kMagnet, 0, 0);
  p.q_OB = Vec4<double>(std::cos(phi / 2), 0, 0, std::sin(phi / 2));
  return p;
}

// [rad] angle between the magnet axis (body x) and the field (O's Y), from the simulator's attitude.
template <typename Sim> double magnet_tilt(const Sim& sim) {
  return std::acos(std::fmin(1.0, std::fabs((sim.C_OB() * Vec3<double>(1, 0, 0))(1))));
}

// [kg m^2/s] L_B = (C_OB J ω)·Ŷ, the angular momentum along the field (O is inertial here).
template <typename Sim> double momentum_along_field(const Sim& sim) {
  return (sim.C_OB() * kJ.cwiseProduct(sim.omega_BN_B()))(1);
}

// The least-energy state of |L_B| = L [kg m^2/s] in field b [T]: the tilt θ [rad] and the rate Ω [rad/s]
// about the field line (bisection on θ, along which L_B grows monotonically from L_crit).
void least_energy_state(double L, double b, double& theta, double& Omega) {
  const double dI = kJ(1) - kJ(0), Omega_c = std::sqrt(kMagnet * b / dI);
  if (L <= kJ(0) * Omega_c) {
    theta = 0.0;
    Omega = L / kJ(0);
    return;
  }
  double lo = 0.0, hi = kPi / 2;
  for (int k = 0; k < 200; ++k) {
    theta = 0.5 * (lo + hi);
    Omega = Omega_c / std::sqrt(std::cos(theta));
    const double c = std::cos(theta), s = std::sin(theta);
    (Omega * (kJ(0) * c * c + kJ(1) * s * s) < L ? lo : hi) = theta;
  }
}

attsim::EddyCurrentDamping<double> eddy_with_time_constant(double tau, double b) {
  attsim::EddyCurrentDamping<double> eddy;
  eddy.enabled = true;
  eddy.set_isotropic(kJ(1) / (tau * b * b));  // τ = I_t/(m_e |B|²) for the transverse rate
  return eddy;
}

}  // namespace

TEST_GROUP(FieldLineRotation){};

TEST(FieldLineRotation, ABodyTurningAboutTheFieldLineWithItsMagnetTiltedByTheClosedFormAngleStaysSo) {
  const double b = field_magnitude(fixed_field(0, Vec3<double>::Zero(), 0.01));
  const double Omega = 0.03, theta = std::acos(kMagnet * b / (Omega * Omega * (kJ(1) - kJ(0))));
  const Vec3<double> axis_B(std::cos(theta), std::sin(theta), 0);  // the field line in body axes
  attsim::Simulator<double> sim;
  CHECK(sim.init(fixed_field(kPi / 2 - theta, Omega * axis_B, 0.01)) == Status::ok);
  DOUBLES_EQUAL(theta, magnet_tilt(sim), 1e-12);
  for (int k = 0; k < 10; ++k) {  // 2000 s, nine turns
    CHECK(sim.step(20000) == Status::ok);
    DOUBLES_EQUAL(theta, magnet_tilt(sim), 1e-7);
    CHECK((sim.omega_BN_B() - Omega * axis_B).norm() < 1e-9);
  }
}

TEST(FieldLineRotation, TheSameStartDoesNotStayWhenTheMagnetTorqueHasTheWrongSign) {
  const double b = field_magnitude(fixed_field(0, Vec3<double>::Zero(), 0.01));
  const double Omega = 0.03, theta = std::acos(kMagnet * b / (Omega * Omega * (kJ(1) - kJ(0))));
  attsim::SimulatorParams<double> p = fixed_field(kPi / 2 - theta, Omega * Vec3<double>(std::cos(theta), std::sin(theta), 0), 0.01);
  p.magnet.m_B = -p.magnet.m_B;  // −m × B: the magnet's torque with its sign flipped
  attsim::Simulator<double> sim;
  CHECK(sim.init(p) == Status::ok);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {  // 2000 s
    CHECK(sim.step(100) == Status::ok);
    worst = std::fmax(worst, std::fabs(magnet_tilt(sim) - theta));
  }
  CHECK(worst > 0.05);
}

TEST(FieldLineRotation, AnotherTiltAtTheSameRateDoesNotStay) {
  const double b = field_magnitude(fixed_field(0, Vec3<double>::Zero(), 0.01));
  const double Omega = 0.03, theta = std::acos(kMagnet * b / (Omega * Omega * (kJ(1) - kJ(0)))) - 0.1;
  attsim::Simulator<double> sim;
  CHECK(sim.init(fixed_field(kPi / 2 - theta, Omega * Vec3<double>(std::cos(theta), std::sin(theta), 0), 0.01)) ==
        Status::ok);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {  // 2000 s
    CHECK(sim.step(100) == Status::ok);
    worst = std::fmax(worst, std::fabs(magnet_tilt(sim) - theta));
  }
  CHECK(worst > 0.05);
}

TEST(FieldLineRotation, RodsAndEddyCurrentsDissipateButKeepTheAngularMomentumAlongAFixedField) {
  const attsim::SimulatorParams<double> p = fixed_field(0.4, Vec3<double>(0.17, 0.09, -0.08), 0.005);
  attsim::HysteresisRods<double> rods;
  rods.enabled = true;
  for (const Vec3<double>& a : {Vec3<double>(0, 1, 0), Vec3<double>(0, 0, 1)}) {
    attsim::HysteresisRod<double>& rod = rods.rods[rods.count++];
    rod = attsim::test::rod_of(1.59, 0.35, 0.73);
    rod.axis_B = a;
    rod.volume = 5e-7;
  }
  attsim::Simulator<double, Passive> sim;
  CHECK(sim.init(p, rods, eddy_with_time_constant(400.0, field_magnitude(p))) == Status::ok);
  const double L0 = momentum_along_field(sim);
  double e0 = 0.0, e1 = 0.0;
  CHECK(sim.conservative_energy(e0) == Status::ok);
  CHECK(sim.step(200000) == Status::ok);  // 1000 s
  CHECK(sim.conservative_energy(e1) == Status::ok);
  CHECK(e1 < e0 - 0.3 * std::fabs(e0));  // the damping has taken 30 % of the energy or more
  DOUBLES_EQUAL(L0, momentum_along_field(sim), 1e-10 * std::fabs(L0));
}

// Eddy currents of τ = 40 s (near critical damping of the magnet's pendulum) take a tumbling body to the least-energy state of its L_B: above
// L_crit the rotation about the field line at the closed-form tilt, below it the magnet on the field line.
TEST(FieldLineRotation, DampingInAFixedFieldEndsInTheLeastEnergyStateOfTheMomentumAlongTheField) {
  for (const Vec3<double>& w0 : {Vec3<double>(0.05, 0.04, 0.03), Vec3<double>(0.02, 0.0005, 0.01)}) {
    const attsim::SimulatorParams<double> p = fixed_field(0.3, w0, 0.02);
    const double b = field_magnitude(p);
    attsim::Simulator<double, Passive> sim;
    CHECK(sim.init(p, eddy_with_time_constant(40.0, b)) == Status::ok);
    const double L = momentum_along_field(sim);
    double theta = 0.0, Omega = 0.0;
    least_energy_state(std::fabs(L), b, theta, Omega);
    CHECK(sim.step(200000) == Status::ok);  // 4000 s = 100 τ
    DOUBLES_EQUAL(theta, magnet_tilt(sim), 1e-6);
    const Vec3<double> w_O = sim.C_OB() * sim.omega_BN_B();
    DOUBLES_EQUAL(std::copysign(Omega, L), w_O(1), 1e-6 * Omega);  // about the field line...
    CHECK(std::hypot(w_O(0), w_O(2)) < 1e-6 * Omega);                  // ...and about it only
  }
}
