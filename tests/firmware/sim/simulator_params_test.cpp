// simulator_params_test.cpp — every validation error is produced by some bad input, and a rejected
// init leaves the simulator as it was.
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <vector>

#include "attsim/sim/simulator.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Status;
using attsim::Vec3;
using P = attsim::SimulatorParams<double>;

namespace {
struct BadInput {
  const char* what;
  std::function<void(P&)> spoil;
  Status expected;
};

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

std::vector<BadInput> bad_inputs() {
  return {
      {"NaN inertia", [](P& p) { p.inertia(1) = kNaN; }, Status::non_finite_parameter},
      {"infinite rate", [](P& p) { p.omega_BN_B(0) = kInf; }, Status::non_finite_parameter},
      {"NaN quaternion", [](P& p) { p.q_OB(3) = kNaN; }, Status::non_finite_parameter},
      {"NaN t0", [](P& p) { p.t0 = kNaN; }, Status::non_finite_parameter},
      {"NaN magnet", [](P& p) { p.magnet.m_B(2) = kNaN; }, Status::non_finite_parameter},
      {"NaN susceptibility", [](P& p) { p.shell.K(0, 0) = kInf; }, Status::non_finite_parameter},
      {"NaN drag lever", [](P& p) { p.aero.r_cp_B(0) = kNaN; }, Status::non_finite_parameter},
      {"NaN inclination", [](P& p) { p.orbit.inclination = kNaN; }, Status::non_finite_parameter},
      {"infinite field", [](P& p) { p.field.equatorial = kInf; }, Status::non_finite_parameter},
      {"zero moment", [](P& p) { p.inertia(2) = 0.0; }, Status::non_positive_inertia},
      {"negative moment", [](P& p) { p.inertia(0) = -0.03; }, Status::non_positive_inertia},
      {"triangle", [](P& p) { p.inertia = Vec3<double>(0.01, 0.01, 0.03); }, Status::inertia_triangle_violated},
      {"zero dt", [](P& p) { p.dt = 0.0; }, Status::invalid_time_step},
      {"negative dt", [](P& p) { p.dt = -0.1; }, Status::invalid_time_step},
      {"NaN dt", [](P& p) { p.dt = kNaN; }, Status::invalid_time_step},
      {"infinite dt", [](P& p) { p.dt = kInf; }, Status::invalid_time_step},
      {"underground", [](P& p) { p.orbit.radius = 6.0e6; }, Status::orbit_below_surface},
      {"zero mu", [](P& p) { p.orbit.mu = 0.0; }, Status::non_positive_gravity_constant},
      {"zero field radius", [](P& p) { p.field.reference_radius = 0.0; }, Status::non_positive_field_radius},
      {"zero quaternion", [](P& p) { p.q_OB.setZero(); }, Status::invalid_initial_quaternion},
      {"asymmetric K", [](P& p) { p.shell.K(0, 1) = 5.0; }, Status::asymmetric_susceptibility},
      {"negative drag", [](P& p) { p.aero.force = -1e-6; }, Status::negative_drag_force},
  };
}
}  // namespace

TEST_GROUP(SimulatorParams){};

TEST(SimulatorParams, DefaultsAreValid) { CHECK(attsim::validate(P{}) == Status::ok); }

TEST(SimulatorParams, EachBadInputGivesItsNamedError) {
  for (const BadInput& b : bad_inputs()) {
    P p;
    b.spoil(p);
    const Status got = attsim::validate(p);
    if (got != b.expected) {
      FAIL((std::string(b.what) + ": expected " + attsim::status_name(b.expected) + ", got " +
            attsim::status_name(got)).c_str());
    }
  }
}

TEST(SimulatorParams, AFlatBodyOnTheTriangleEqualityIsAccepted) {
  P p;
  p.inertia = Vec3<double>(0.01, 0.02, 0.03);
  CHECK(attsim::validate(p) == Status::ok);
  attsim::SimulatorParams<float> pf;
  pf.inertia = Vec3<float>(0.1f, 0.2f, 0.3f);
  CHECK(attsim::validate(pf) == Status::ok);
}

TEST(SimulatorParams, NonUnitAndTinyQuaternionsAreNormalised) {
  for (double s : {1e-300, 1e-5, 3.0, 1e300}) {
    P p;
    p.q_OB = attsim::Vec4<double>(s, s, 0, 0);
    attsim::Simulator<double> sim;
    CHECK(sim.init(p) == Status::ok);
    DOUBLES_EQUAL(1.0, sim.q_OB().norm(), 1e-15);
    DOUBLES_EQUAL(std::sqrt(0.5), sim.q_OB()(0), 1e-15);
  }
}

TEST(SimulatorParams, ARejectedInitLeavesAWorkingSimulatorUntouched) {
  attsim::Simulator<double> sim;
  P good;
  good.omega_BN_B = Vec3<double>(0.01, 0.02, 0.03);
  CHECK(sim.init(good) == Status::ok);
  CHECK(sim.step(5) == Status::ok);
  const attsim::StateVector<double> before = sim.state();
  const double t_before = sim.time();
  P bad = good;
  bad.dt = -1.0;
  CHECK(sim.init(bad) == Status::invalid_time_step);
  CHECK(std::memcmp(before.data(), sim.state().data(), sizeof(double) * 7) == 0);
  DOUBLES_EQUAL(t_before, sim.time(), 0.0);
  CHECK(sim.step(1) == Status::ok);
}
