// open_model_test.cpp — a model written here, outside attsim, runs in attsim's simulator: a constant
// body torque (no state) and a first-order lag (one state variable), checked against their closed forms.
#include <cmath>
#include <cstdint>
#include <limits>

#include "attsim/sim/simulator.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Status;
using attsim::Vec3;

namespace {

// A constant torque in body axes: not derived from a potential, reads nothing.
struct ConstantBodyTorque {
  bool enabled = false;
  Vec3<double> torque_B = Vec3<double>::Zero();  // [N m]
  static constexpr bool magnetic = false;
  static constexpr bool conservative = false;
  Vec3<double> torque(const attsim::TorqueContext<double>&) const noexcept { return torque_B; }
  Status validate() const noexcept { return attsim::all_finite(torque_B) ? Status::ok : Status::non_finite_parameter; }
};

// A torque about body z that follows the body's z rate with a lag: τ_z = s, ds/dt = (−k ω_z − s)/τ.
// One state variable, reads the stage's rate.
struct LaggedDamper {
  bool enabled = false;
  double gain = 0.0;      // [N m s] k
  double lag = 1.0;       // [s] τ
  static constexpr int state_size = 1;
  static constexpr bool magnetic = false;
  static constexpr bool conservative = false;
  static constexpr bool needs_rates = true;
  Vec3<double> torque(const attsim::RateContext<double>& c, const double* s, double* ds) const noexcept {
    ds[0] = (-gain * c.omega_BN_B(2) - s[0]) / lag;
    return Vec3<double>(0.0, 0.0, s[0]);
  }
  void initial_state(const attsim::RateContext<double>&, double* s) const noexcept { s[0] = 0.0; }
  std::uint32_t constrain(double*) const noexcept { return 0u; }
  Status validate() const noexcept { return lag > 0.0 ? Status::ok : Status::invalid_time_step; }
};

using WithConstant = attsim::ModelSet<double, attsim::GravityGradient<double>, ConstantBodyTorque>;
using WithDamper = attsim::ModelSet<double, LaggedDamper>;

attsim::SimulatorParams<double> free_body() {
  attsim::SimulatorParams<double> p;
  p.gravity_gradient.enabled = false;
  p.orbit.mu = 1e-30;  // ω0 ≈ 1e-20 rad/s: the orbital frame is inertial to the digits checked
  p.inertia = Vec3<double>(0.03, 0.03, 0.006);
  p.dt = 0.01;
  return p;
}

}  // namespace

TEST_GROUP(OpenModel){};

// About a principal axis from rest, J ω̇ = τ: ω_z(t) = τ t / C, exactly linear (RK4 is exact here).
TEST(OpenModel, AConstantBodyTorqueDefinedInTheTestSpinsTheBodyUpLinearly) {
  attsim::Simulator<double, WithConstant> sim;
  ConstantBodyTorque m;
  m.enabled = true;
  m.torque_B = Vec3<double>(0.0, 0.0, 3e-6);
  CHECK(sim.init(free_body(), m) == Status::ok);
  CHECK(sim.step(1000) == Status::ok);  // 10 s
  DOUBLES_EQUAL(3e-6 * 10.0 / 0.006, sim.omega_BN_B()(2), 1e-15);
  DOUBLES_EQUAL(0.0, sim.omega_BN_B().head<2>().norm(), 1e-18);
  DOUBLES_EQUAL(3e-6, sim.torques().of<ConstantBodyTorque>()(2), 0.0);
  double e = 0.0;
  CHECK(sim.energy(e) == Status::energy_undefined);  // a non-conservative model is on
}

TEST(OpenModel, ADisabledUserModelLeavesTheStandardMotionAndTheEnergyDefined) {
  attsim::Simulator<double, WithConstant> sim;
  attsim::SimulatorParams<double> p = free_body();
  p.omega_BN_B = Vec3<double>(0.0, 0.0, 0.1);
  CHECK(sim.init(p) == Status::ok);
  CHECK(sim.step(100) == Status::ok);
  DOUBLES_EQUAL(0.1, sim.omega_BN_B()(2), 1e-15);
  double e = 0.0;
  CHECK(sim.energy(e) == Status::ok);
}

TEST(OpenModel, AnInvalidUserModelIsRejectedByInitWithItsOwnStatus) {
  attsim::Simulator<double, WithConstant> sim;
  ConstantBodyTorque m;
  m.torque_B(0) = std::numeric_limits<double>::quiet_NaN();
  CHECK(sim.init(free_body(), m) == Status::non_finite_parameter);
  CHECK_FALSE(sim.initialised());
}

// The lag's state is integrated with the attitude: with C ω̇ = s and τ ṡ = −k ω − s, ω obeys
// C τ ω̈ + C ω̇ + k ω = 0. Critically damped for k = C/(4τ): ω(t) = ω0 (1 + t/(2τ)) e^(−t/(2τ)) with
// s(0) = 0 (ω̇(0) = 0).
TEST(OpenModel, AUserModelWithItsOwnStateIsIntegratedWithTheAttitude) {
  attsim::Simulator<double, WithDamper> sim;
  LaggedDamper d;
  d.enabled = true;
  d.lag = 2.0;
  d.gain = 0.006 / (4.0 * d.lag);
  attsim::SimulatorParams<double> p = free_body();
  p.omega_BN_B = Vec3<double>(0.0, 0.0, 0.2);
  CHECK(sim.init(p, d) == Status::ok);
  LONGS_EQUAL(8, decltype(sim)::State::RowsAtCompileTime);
  CHECK(sim.step(1000) == Status::ok);  // 10 s
  const double t = 10.0, a = t / (2.0 * d.lag);
  DOUBLES_EQUAL(0.2 * (1.0 + a) * std::exp(-a), sim.omega_BN_B()(2), 1e-10);
  // s = C ω̇ with ω̇ = −ω0 a e^(−a) / (2τ).
  DOUBLES_EQUAL(0.006 * (-0.2 * a * std::exp(-a) / (2.0 * d.lag)), sim.state_of<LaggedDamper>()[0], 1e-12);
  // The damper says it is not conservative, so the set has no Jacobi integral while it is enabled.
  double e = 0.0;
  CHECK(sim.energy(e) == Status::energy_undefined);
}
