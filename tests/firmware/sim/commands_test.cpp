// commands_test.cpp — the command inputs of ClosedLoopModels (a commanded dipole and a commanded body
// torque, held between steps) and the magnetometer read-out, against closed forms and the free plant.
#include <cmath>
#include <cstring>
#include <limits>

#include "attsim/sim/closed_loop_models.hpp"
#include "attsim/sim/simulator.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Status;
using attsim::Vec3;

namespace {

using LoopSim = attsim::Simulator<double, attsim::ClosedLoopModels<double>>;
using FreeSim = attsim::Simulator<double>;

constexpr double kPi = 3.14159265358979323846;

// A free body: no torque, and an orbital rate of ~1e-20 rad/s (the orbital frame is inertial).
attsim::SimulatorParams<double> free_body() {
  attsim::SimulatorParams<double> p;
  p.gravity_gradient.enabled = false;
  p.orbit.mu = 1e-30;
  p.inertia = Vec3<double>(0.03, 0.025, 0.006);
  p.dt = 0.01;
  return p;
}

// A tumbling 3U body on a 51.6° orbit with gravity gradient and a magnet (every code path of the field).
attsim::SimulatorParams<double> inclined() {
  attsim::SimulatorParams<double> p;
  p.orbit.inclination = 51.6 * kPi / 180.0;
  p.orbit.arg_latitude0 = 0.4;
  p.inertia = Vec3<double>(0.03, 0.025, 0.006);
  p.magnet.enabled = true;
  p.magnet.m_B = Vec3<double>(0.0, 0.0, 0.01);
  p.omega_BN_B = Vec3<double>(0.17, 0.09, -0.08);
  p.q_OB = attsim::Vec4<double>(0.9, 0.1, -0.3, 0.2);
  p.dt = 0.1;
  return p;
}

bool same_bits(const LoopSim::State& a, const LoopSim::State& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 7) == 0; }

}  // namespace

TEST_GROUP(Commands){};

// About a principal axis from rest, C ω̇_z = τ_z: ω_z is piecewise linear in t, and each command acts
// exactly from the step after it is set (RK4 is exact for a constant ω̇).
TEST(Commands, ACommandedTorqueActsFromTheNextStepAndIsHeldUntilChanged) {
  LoopSim sim;
  CHECK(sim.init(free_body()) == Status::ok);
  CHECK(sim.step(100) == Status::ok);  // 1 s without a command
  DOUBLES_EQUAL(0.0, sim.omega_BN_B().norm(), 0.0);
  const double tau = 3e-6, C = 0.006;
  CHECK(sim.set_command_torque(Vec3<double>(0.0, 0.0, tau)) == Status::ok);
  CHECK(sim.step(100) == Status::ok);  // 1 s at +τ
  DOUBLES_EQUAL(tau * 1.0 / C, sim.omega_BN_B()(2), 1e-15);
  CHECK(sim.step(50) == Status::ok);   // held: 1.5 s at +τ in all
  DOUBLES_EQUAL(tau * 1.5 / C, sim.omega_BN_B()(2), 1e-15);
  CHECK(sim.set_command_torque(Vec3<double>(0.0, 0.0, -2.0 * tau)) == Status::ok);
  CHECK(sim.step(100) == Status::ok);  // 1 s at −2τ
  DOUBLES_EQUAL(tau * (1.5 - 2.0) / C, sim.omega_BN_B()(2), 1e-15);
  DOUBLES_EQUAL(0.0, sim.omega_BN_B().head<2>().norm(), 0.0);
  DOUBLES_EQUAL(-2.0 * tau, sim.torques().of<attsim::CommandedTorque<double>>()(2), 0.0);
}

// A commanded dipole m in the field is the torque of a permanent magnet m (docs/model.md §4): the same
// motion (to round-off: the sums run in another order).
TEST(Commands, ACommandedDipoleMovesTheBodyAsAPermanentMagnetOfTheSameMoment) {
  attsim::SimulatorParams<double> p = inclined();
  FreeSim magnet;
  CHECK(magnet.init(p) == Status::ok);
  p.magnet.enabled = false;
  LoopSim commanded;
  CHECK(commanded.init(p) == Status::ok);
  CHECK(commanded.set_command_dipole(Vec3<double>(0.0, 0.0, 0.01)) == Status::ok);
  CHECK(magnet.step(20000) == Status::ok);
  CHECK(commanded.step(20000) == Status::ok);
  DOUBLES_EQUAL(0.0, (magnet.q_OB() - commanded.q_OB()).norm(), 1e-11);
  DOUBLES_EQUAL(0.0, (magnet.omega_BN_B() - commanded.omega_BN_B()).norm(), 1e-12);
  // And the magnet matters here: without it the body is elsewhere.
  p.magnet.enabled = false;
  FreeSim none;
  CHECK(none.init(p) == Status::ok);
  CHECK(none.step(20000) == Status::ok);
  CHECK((none.q_OB() - commanded.q_OB()).norm() > 1e-3);
}

// A zero command is no command: the steps are bit-identical to the plant without command inputs,
// before any command and after a nonzero one has been withdrawn.
TEST(Commands, AZeroCommandLeavesTheFreePlantBitForBit) {
  const attsim::SimulatorParams<double> p = inclined();
  FreeSim free_plant;
  LoopSim loop;
  CHECK(free_plant.init(p) == Status::ok);
  CHECK(loop.init(p) == Status::ok);
  CHECK(loop.set_command_dipole(Vec3<double>(0.1, 0.0, 0.0)) == Status::ok);
  CHECK(loop.set_command_torque(Vec3<double>(0.0, 1e-6, 0.0)) == Status::ok);
  CHECK(loop.set_command_dipole(Vec3<double>::Zero()) == Status::ok);
  CHECK(loop.set_command_torque(Vec3<double>(-0.0, 0.0, 0.0)) == Status::ok);
  CHECK(free_plant.step(3000) == Status::ok);
  CHECK(loop.step(3000) == Status::ok);
  CHECK(same_bits(free_plant.state(), loop.state()));

  // After commanded steps, withdrawn: one step from the state reached is the free plant's step.
  CHECK(loop.set_command_dipole(Vec3<double>(0.2, -0.1, 0.05)) == Status::ok);
  CHECK(loop.set_command_torque(Vec3<double>(1e-6, 0.0, -2e-6)) == Status::ok);
  CHECK(loop.step(500) == Status::ok);
  CHECK(loop.set_command_dipole(Vec3<double>::Zero()) == Status::ok);
  CHECK(loop.set_command_torque(Vec3<double>::Zero()) == Status::ok);
  const LoopSim::State x = loop.state();
  LoopSim::State free_next, loop_next;
  attsim::Rk4<LoopSim::State> rk;
  rk.step(free_plant.dynamics(), x, loop.time(), p.dt, free_next);
  rk.step(loop.dynamics(), x, loop.time(), p.dt, loop_next);
  CHECK(same_bits(free_next, loop_next));
}

TEST(Commands, ANonFiniteCommandIsRefusedAndChangesNothing) {
  const attsim::SimulatorParams<double> p = inclined();
  LoopSim refused, twin;
  CHECK(refused.init(p) == Status::ok);
  CHECK(twin.init(p) == Status::ok);
  const Vec3<double> m(0.05, 0.0, -0.02), tau(0.0, 2e-7, 0.0);
  CHECK(refused.set_command_dipole(m) == Status::ok && twin.set_command_dipole(m) == Status::ok);
  CHECK(refused.set_command_torque(tau) == Status::ok && twin.set_command_torque(tau) == Status::ok);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  CHECK(refused.set_command_dipole(Vec3<double>(0.0, nan, 0.0)) == Status::non_finite_parameter);
  CHECK(refused.set_command_torque(Vec3<double>(-inf, 0.0, 0.0)) == Status::non_finite_parameter);
  CHECK(refused.step(1000) == Status::ok);
  CHECK(twin.step(1000) == Status::ok);
  CHECK(same_bits(refused.state(), twin.state()));
  CHECK(refused.models().get<attsim::CommandedDipole<double>>().m_B == m);
}

// B_O = B_e (R_ref/R)³ (sin i cos u, cos i, −2 sin i sin u) (docs/model.md §4); with B = O at t0 the
// magnetometer reads B_O, and at any attitude its magnitude is B_e (R_ref/R)³ √(1 + 3 sin²i sin²u).
TEST(Commands, TheMagnetometerReadsTheDipoleFieldOfTheOrbitInBodyAxes) {
  attsim::SimulatorParams<double> p = inclined();
  p.q_OB = attsim::Vec4<double>(1.0, 0.0, 0.0, 0.0);
  LoopSim sim;
  CHECK(sim.init(p) == Status::ok);
  const double R = p.orbit.radius, ratio = p.field.reference_radius / R;
  const double b = p.field.equatorial * ratio * ratio * ratio, si = std::sin(p.orbit.inclination);
  const double u0 = p.orbit.arg_latitude0;
  const Vec3<double> B0 = sim.field_body();
  DOUBLES_EQUAL(b * si * std::cos(u0), B0(0), 1e-15 * b);
  DOUBLES_EQUAL(b * std::cos(p.orbit.inclination), B0(1), 1e-15 * b);
  DOUBLES_EQUAL(-2.0 * b * si * std::sin(u0), B0(2), 1e-15 * b);
  CHECK(sim.step(7000) == Status::ok);  // 700 s of tumbling
  const double u = u0 + std::sqrt(p.orbit.mu / (R * R * R)) * sim.time();
  DOUBLES_EQUAL(b * std::sqrt(1.0 + 3.0 * si * si * std::sin(u) * std::sin(u)), sim.field_body().norm(), 1e-13 * b);
  // The standard set reads the same field (no magnetic model needs to be on).
  p.magnet.enabled = false;
  FreeSim plain;
  CHECK(plain.init(p) == Status::ok);
  DOUBLES_EQUAL(B0(0), plain.field_body()(0), 0.0);
  DOUBLES_EQUAL(B0(2), plain.field_body()(2), 0.0);
}

// E is an integral of the plant on an equatorial orbit; a nonzero command makes it none.
TEST(Commands, TheEnergyIsUndefinedWhileACommandIsNonzero) {
  attsim::SimulatorParams<double> p = inclined();
  p.orbit.inclination = 0.0;
  LoopSim sim;
  CHECK(sim.init(p) == Status::ok);
  double e = 0.0;
  CHECK(sim.energy(e) == Status::ok);
  CHECK(sim.set_command_torque(Vec3<double>(0.0, 0.0, 1e-7)) == Status::ok);
  CHECK(sim.energy(e) == Status::energy_undefined);
  CHECK(sim.conservative_energy(e) == Status::ok);
  CHECK(sim.set_command_torque(Vec3<double>::Zero()) == Status::ok);
  CHECK(sim.set_command_dipole(Vec3<double>(0.0, 0.1, 0.0)) == Status::ok);
  CHECK(sim.energy(e) == Status::energy_undefined);
  CHECK(sim.set_command_dipole(Vec3<double>::Zero()) == Status::ok);
  CHECK(sim.energy(e) == Status::ok);
}

TEST(Commands, CommandsNeedAnInitialisedSimulatorAndInitClearsThem) {
  LoopSim sim;
  CHECK(sim.set_command_dipole(Vec3<double>(0.1, 0.0, 0.0)) == Status::not_initialised);
  CHECK(sim.set_command_torque(Vec3<double>(0.1, 0.0, 0.0)) == Status::not_initialised);
  CHECK(sim.init(free_body()) == Status::ok);
  CHECK(sim.set_command_torque(Vec3<double>(0.0, 0.0, 1e-6)) == Status::ok);
  CHECK(sim.init(free_body()) == Status::ok);
  CHECK(sim.step(100) == Status::ok);
  DOUBLES_EQUAL(0.0, sim.omega_BN_B().norm(), 0.0);
}
