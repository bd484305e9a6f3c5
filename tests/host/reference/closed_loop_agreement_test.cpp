// closed_loop_agreement_test.cpp — a closed loop checked independently: the firmware (quaternion, RK4,
// double) runs B-dot detumbling (tests/support/bdot.h), and the reference (direction cosines, RKF7(8),
// long double) is driven by the very commands the firmware's loop produced, restarting at each change,
// so any difference between the two is the integrators'.
//
// Scenario: 3U body on a 500 km, 51.6° orbit with gravity gradient, started at (10, 5, 5) °/s and 20°
// off the orbital frame; m = −k ΔB_B/Δt every 1 s, saturated at 0.2 A m² per axis; 3000 s (the rate
// falls to ~0.5 °/s). RK4's global error goes as dt⁴: at dt = 0.1 s it is the dominant difference,
// and halving dt must shrink it about 16-fold (measured ratios are printed), which round-off or a
// mismatch in the model (a wrong sign, frame or timing of the commands) would not do.
#include <cmath>
#include <cstdint>
#include <vector>

#include "attsim/sim/closed_loop_models.hpp"
#include "attsim/sim/simulator.hpp"
#include "cli/attitude_error.hpp"
#include "reference/reference_propagator.hpp"
#include "support/bdot.h"

#include "CppUTest/TestHarness.h"

using attsim::Status;
using attsim::Vec3;
namespace reference = attsim::host::reference;
using reference::Real;

namespace {

using LoopSim = attsim::Simulator<double, attsim::ClosedLoopModels<double>>;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

attsim::SimulatorParams<double> plant(double dt) {
  attsim::SimulatorParams<double> p;
  p.orbit.inclination = 51.6 * kDeg;
  p.inertia = Vec3<double>(0.03, 0.025, 0.006);
  p.omega_BN_B = Vec3<double>(10.0, 5.0, 5.0) * kDeg;
  p.q_OB = attsim::Vec4<double>(std::cos(10.0 * kDeg), std::sin(10.0 * kDeg), 0.0, 0.0);  // 20° about x
  p.dt = dt;
  return p;
}

struct Errors {
  double angle = 0;     // [rad] max attitude difference at the report times
  double rate = 0;      // [rad/s] max rate difference
  double final_rate = 0;  // [rad/s] |ω| of the firmware at the end
  std::size_t commands = 0;
};

// The firmware's closed loop, its commands replayed through the reference (replay_delay [s] later than
// the firmware took them, for the sensitivity check); report every 100 s.
Errors closed_loop(double dt, double gain, double replay_delay = 0.0) {
  const attsim::SimulatorParams<double> p = plant(dt);
  LoopSim sim;
  CHECK(sim.init(p) == Status::ok);
  const auto steps = static_cast<std::uint32_t>(std::lround(1.0 / dt));
  std::vector<reference::ReferenceCommand> commands;
  std::vector<Real> times;
  std::vector<attsim::Vec4<double>> q_fw;
  std::vector<Vec3<double>> w_fw;
  Vec3<double> B_prev = sim.field_body();
  CHECK(sim.step(steps) == Status::ok);
  for (int k = 1; k <= 3000; ++k) {
    if (k % 100 == 0) {
      times.push_back(Real(sim.time()));
      q_fw.push_back(sim.q_OB());
      w_fw.push_back(sim.omega_BN_B());
    }
    const Vec3<double> B_now = sim.field_body();
    double m[3];
    bdot_command(B_prev.data(), B_now.data(), 1.0, gain, 0.2, m);
    CHECK(sim.set_command_dipole(Vec3<double>(m[0], m[1], m[2])) == Status::ok);
    reference::ReferenceCommand c;
    c.t = Real(sim.time() + replay_delay);
    c.m_B = Vec3<Real>(Real(m[0]), Real(m[1]), Real(m[2]));
    commands.push_back(c);
    CHECK(sim.step(steps) == Status::ok);
    B_prev = B_now;
  }
  reference::ReferenceOptions o;
  o.tolerance = 1e-15L;
  const reference::ReferenceRun ref = reference::propagate_reference_commanded(p, commands, times, o);
  CHECK_EQUAL(times.size(), ref.samples.size());
  Errors e;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const attsim::Vec4<Real> q = q_fw[i].cast<Real>();
    e.angle = std::fmax(e.angle, double(attsim::cli::attitude_error_angle(q, ref.samples[i].C_OB)));
    e.rate = std::fmax(e.rate, double((w_fw[i].cast<Real>() - ref.samples[i].omega_BN_B).norm()));
  }
  e.final_rate = sim.omega_BN_B().norm();
  e.commands = commands.size();
  return e;
}

}  // namespace

TEST_GROUP(ClosedLoopAgreesWithReference){};

TEST(ClosedLoopAgreesWithReference, BdotDetumblingUnderTheFirmwaresCommandsToRk4sOrder) {
  const Errors coarse = closed_loop(0.1, 1.5e5);
  const Errors fine = closed_loop(0.05, 1.5e5);
  UT_PRINT(StringFromFormat("measured: dt 0.1 s: %.3e rad, %.3e rad/s; dt 0.05 s: %.3e rad, %.3e rad/s; "
                            "ratios %.1f, %.1f; final rate %.3f deg/s; %zu commands",
                            coarse.angle, coarse.rate, fine.angle, fine.rate, coarse.angle / fine.angle,
                            coarse.rate / fine.rate, coarse.final_rate / kDeg, coarse.commands)
               .asCharString());
  CHECK(coarse.final_rate < 1.0 * kDeg);  // the loop did act: from 12.2 °/s
  // Fourth order: the difference falls 16-fold when dt is halved (within 20 %), so it is RK4's own.
  CHECK(coarse.angle / fine.angle > 13.0 && coarse.angle / fine.angle < 19.0);
  CHECK(coarse.rate / fine.rate > 13.0 && coarse.rate / fine.rate < 19.0);
  // Its size: measured 1.4e-5 rad and 5e-8 rad/s at dt = 0.1 s. One command period with the wrong sign
  // (0.2 A m² in ~40 µT, 1 s) would move the rate by ~3e-4 rad/s, four orders above.
  CHECK(coarse.angle < 3e-5);
  CHECK(coarse.rate < 1e-7);
}

// The same with the loop open (k = 0): the reference restarts at every (zero) command and the two
// still agree to RK4's error of the free tumbling (measured 4e-7 rad).
TEST(ClosedLoopAgreesWithReference, TheOpenLoopAgreesToo) {
  const Errors e = closed_loop(0.1, 0.0);
  UT_PRINT(StringFromFormat("measured: open loop, dt 0.1 s: %.3e rad, %.3e rad/s", e.angle, e.rate).asCharString());
  CHECK(e.final_rate > 10.0 * kDeg);
  CHECK(e.angle < 1e-6);
}

// The check sees the command timing: the same commands replayed one step (0.1 s) late differ from the
// firmware's run by far more than RK4's error.
TEST(ClosedLoopAgreesWithReference, CommandsReplayedOneStepLateAreSeen) {
  const Errors e = closed_loop(0.1, 1.5e5, 0.1);
  UT_PRINT(StringFromFormat("measured: commands 0.1 s late: %.3e rad, %.3e rad/s", e.angle, e.rate).asCharString());
  CHECK(e.rate > 1e-6);
}
