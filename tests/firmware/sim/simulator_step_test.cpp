// simulator_step_test.cpp — the fixed-step loop: tick time, normalisation, all-or-nothing steps (the
// state and its error term).
#include <cmath>
#include <cstring>

#include "attsim/sim/simulator.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Status;
using attsim::Vec3;

TEST_GROUP(SimulatorStep){};

TEST(SimulatorStep, TimeIsTicksTimesStepWithoutAccumulatedRounding) {
  attsim::SimulatorParams<double> p;
  p.dt = 0.1;
  p.t0 = 100.0;
  attsim::Simulator<double> sim;
  CHECK(sim.init(p) == Status::ok);
  for (int i = 0; i < 10; ++i) CHECK(sim.step(1000) == Status::ok);
  CHECK(sim.ticks() == 10000u);
  DOUBLES_EQUAL(100.0 + 10000 * 0.1, sim.time(), 0.0);
}

TEST(SimulatorStep, QuaternionStaysUnitToRoundOff) {
  attsim::SimulatorParams<float> p;
  p.omega_BN_B = Vec3<float>(0.3f, -0.2f, 0.5f);
  attsim::Simulator<float> sim;
  CHECK(sim.init(p) == Status::ok);
  for (int i = 0; i < 100; ++i) {
    CHECK(sim.step(100) == Status::ok);
    DOUBLES_EQUAL(1.0, static_cast<double>(sim.q_OB().norm()), 4e-7);
  }
}

TEST(SimulatorStep, AStepThatWouldOverflowIsRejectedAndTheStateIsBitIdentical) {
  attsim::SimulatorParams<double> p;
  p.omega_BN_B = Vec3<double>(1e160, 2e160, -1e160);  // finite, but ω × Jω overflows
  attsim::Simulator<double> sim;
  CHECK(sim.init(p) == Status::ok);
  const attsim::StateVector<double> before = sim.state(), error_before = sim.error_term();
  CHECK(sim.step(3) == Status::non_finite_state);
  CHECK(std::memcmp(before.data(), sim.state().data(), sizeof(double) * 7) == 0);
  CHECK(std::memcmp(error_before.data(), sim.error_term().data(), sizeof(double) * 7) == 0);
  CHECK(sim.ticks() == 0u);
  CHECK(sim.faulted());
  CHECK(sim.step(1) == Status::simulator_faulted);
  CHECK(std::memcmp(before.data(), sim.state().data(), sizeof(double) * 7) == 0);
}

TEST(SimulatorStep, AFailureLateInAMultiStepCallRollsTheWholeCallBack) {
  // A symmetric top spinning at r = 50 rad/s nutates at λ = r (C − A)/A = −40 rad/s; with dt = 0.1 s,
  // |λ dt| = 4 lies outside RK4's stability interval (2.83), so the transverse rate grows about 7.6×
  // per step and overflows float after a few tens of steps, while r stays exactly constant.
  attsim::SimulatorParams<float> p;
  p.gravity_gradient.enabled = false;
  p.omega_BN_B = Vec3<float>(1.0f, 0.0f, 50.0f);
  attsim::Simulator<float> sim;
  CHECK(sim.init(p) == Status::ok);
  CHECK(sim.step(1) == Status::ok);
  const attsim::StateVector<float> before = sim.state(), error_before = sim.error_term();
  CHECK(error_before != attsim::StateVector<float>::Zero());  // the error term is part of what is restored
  const std::uint32_t ticks = sim.ticks();
  CHECK(sim.step(1000000) == Status::non_finite_state);
  CHECK(std::memcmp(before.data(), sim.state().data(), sizeof(float) * 7) == 0);
  CHECK(std::memcmp(error_before.data(), sim.error_term().data(), sizeof(float) * 7) == 0);
  CHECK(sim.ticks() == ticks);
}

TEST(SimulatorStep, RefusesAbsurdStepCountsAndAnUninitialisedSimulator) {
  attsim::Simulator<double> sim;
  CHECK(sim.step(1) == Status::not_initialised);
  double e = 0.0;
  CHECK(sim.energy(e) == Status::not_initialised);
  CHECK(sim.init(attsim::SimulatorParams<double>{}) == Status::ok);
  CHECK(sim.step(attsim::Simulator<double>::max_steps_per_call + 1) == Status::step_count_too_large);
  CHECK(sim.ticks() == 0u);
  CHECK_FALSE(sim.faulted());
}

TEST(SimulatorStep, EnergyIsUndefinedOnAnInclinedOrbitWithAMagnet) {
  attsim::SimulatorParams<double> p;
  p.orbit.inclination = 0.9;
  p.magnet.enabled = true;
  p.magnet.m_B = Vec3<double>(0, 0, 0.1);
  attsim::Simulator<double> sim;
  CHECK(sim.init(p) == Status::ok);
  double e = 42.0;
  CHECK(sim.energy(e) == Status::energy_undefined);
  DOUBLES_EQUAL(42.0, e, 0.0);
}

TEST(SimulatorStep, TelemetryTotalIsTheSumOfTheEnabledContributions) {
  attsim::SimulatorParams<double> p;
  p.magnet.enabled = true;
  p.magnet.m_B = Vec3<double>(0.1, 0, 0.2);
  p.aero.enabled = true;
  p.aero.force = 1e-6;
  p.aero.r_cp_B = Vec3<double>(0.01, 0.02, 0);
  p.q_OB = attsim::Vec4<double>(0.9, 0.1, -0.3, 0.2);
  attsim::Simulator<double> sim;
  CHECK(sim.init(p) == Status::ok);
  const auto t = sim.torques();
  const Vec3<double>& gg = t.of<attsim::GravityGradient<double>>();
  const Vec3<double>& magnet = t.of<attsim::PermanentDipole<double>>();
  const Vec3<double>& aero = t.of<attsim::AerodynamicDrag<double>>();
  CHECK(gg.norm() > 0.0);
  CHECK(magnet.norm() > 0.0);
  DOUBLES_EQUAL(0.0, t.of<attsim::InducedMagnetization<double>>().norm(), 0.0);  // off
  CHECK(aero.norm() > 0.0);
  DOUBLES_EQUAL(0.0, (t.total - (gg + magnet + aero)).norm(), 1e-20);
}
