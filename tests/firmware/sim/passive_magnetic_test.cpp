// passive_magnetic_test.cpp — hysteresis rods and eddy currents in the simulator, in a field held fixed
// (ω0 ≈ 0, equatorial: B_B turns only with the body), against identities and closed forms:
//   work: the kinetic energy changes by exactly Σ V ∫ B dH of the rods;
//   spin-down: about the major axis, perpendicular to B, with n rods in the spin plane, ω falls linearly
//     at n V A/(2π I), A the steady loop area at the field's H amplitude (hysteresis_loop.hpp);
//   eddy currents: the rate perpendicular to B decays as e^(−t/τ), τ = I/(m |B|²), the parallel rate stays;
//     with an anisotropic tensor, a spin about a body axis perpendicular to B decays, stays or slows by the
//     turned angle as the tensor's place in B × (M dB/dt) says;
// and the same checks fail when either model's torque has the wrong sign.
#include <cmath>
#include <cstdint>

#include "attsim/sim/passive_magnetic_models.hpp"
#include "attsim/sim/simulator.hpp"
#include "support/held_field.hpp"
#include "support/hysteresis_loop.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Status;
using attsim::Vec3;

namespace {

using Passive = attsim::PassiveMagneticModels<double>;
using Rods = attsim::HysteresisRods<double>;
using Eddy = attsim::EddyCurrentDamping<double>;
constexpr double kMu0 = attsim::Constants<double>::vacuum_permeability;

// A model with its torque negated (its state equation kept): a plausible coding slip.
template <typename Model> struct Flipped : Model {
  Vec3<double> torque(const attsim::RateContext<double>& c, const double* s, double* ds) const noexcept {
    return -Model::torque(c, s, ds);
  }
  Vec3<double> torque(const attsim::RateContext<double>& c) const noexcept { return -Model::torque(c); }
};

// The held field (support/held_field.hpp): q_OB = 1, so B_B = (0, b0, 0) until the body turns.
using attsim::test::field_magnitude;
using attsim::test::held_field;

double kinetic(const Vec3<double>& J, const Vec3<double>& w) { return 0.5 * w.dot(J.cwiseProduct(w)); }

// n rods of the first material of Table 2 (V = 5e-7 m³) along the given body axes.
Rods rods_along(std::initializer_list<Vec3<double>> axes) {
  Rods r;
  r.enabled = true;
  for (const Vec3<double>& a : axes) {
    attsim::HysteresisRod<double>& rod = r.rods[r.count++];
    rod = attsim::test::rod_of(1.59, 0.35, 0.73);
    rod.axis_B = a;
    rod.volume = 5e-7;
  }
  return r;
}

// Slope dω_z/dt [rad/s²] of a body spinning about z (major axis) with the given rods, fitted between
// t = 20 s and the end of a 200 s run (least squares over the samples at every 1 s).
template <typename Set, typename RodModel> double spin_down_slope(const RodModel& rods) {
  const Vec3<double> J(0.01, 0.012, 0.02);
  attsim::Simulator<double, Set> sim;
  CHECK(sim.init(held_field(J, Vec3<double>(0, 0, 2.0), 0.002), rods) == Status::ok);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (int k = 1; k <= 200; ++k) {
    CHECK(sim.step(500) == Status::ok);
    if (k < 20) continue;
    const double t = sim.time(), w = sim.omega_BN_B()(2);
    sx += t;
    sy += w;
    sxx += t * t;
    sxy += t * w;
    ++n;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

TEST_GROUP(PassiveMagnetic){};

TEST(PassiveMagnetic, KineticEnergyChangesByTheRodsWorkSumOfVTimesTheIntegralOfBdH) {
  const Vec3<double> J(0.01, 0.012, 0.02);
  const attsim::SimulatorParams<double> p = held_field(J, Vec3<double>(0.3, -0.2, 1.5), 0.002);
  const Rods rods = rods_along({Vec3<double>(1, 0, 0), Vec3<double>(0, 1, 1), Vec3<double>(0.3, -1, 0.2)});
  attsim::Simulator<double, Passive> sim;
  CHECK(sim.init(p, rods) == Status::ok);
  const auto field_H = [&](int i) {
    const auto c = sim.dynamics().context(sim.state(), sim.time());
    return rods.rods[i].axis_B.normalized().dot(c.B_B) / kMu0;
  };
  double H_prev[3], B_prev[3], work = 0.0;
  for (int i = 0; i < 3; ++i) {
    H_prev[i] = field_H(i);
    B_prev[i] = sim.state_of<Rods>()[i];
  }
  const double T0 = kinetic(J, sim.omega_BN_B());
  for (int k = 0; k < 20000; ++k) {  // 40 s, about ten turns
    CHECK(sim.step(1) == Status::ok);
    for (int i = 0; i < 3; ++i) {
      const double H = field_H(i), B = sim.state_of<Rods>()[i];
      work += rods.rods[i].volume * 0.5 * (B + B_prev[i]) * (H - H_prev[i]);  // trapezoid V ∫ B dH
      H_prev[i] = H;
      B_prev[i] = B;
    }
  }
  const double dT = kinetic(J, sim.omega_BN_B()) - T0;
  CHECK(dT < 0.0);  // the rods dissipate
  DOUBLES_EQUAL(work, dT, 1e-4 * std::fabs(dT));
  LONGS_EQUAL(0u, sim.held_mask());
}

TEST(PassiveMagnetic, ASpinAboutTheMajorAxisSlowsLinearlyAtNVAOverTwoPiI) {
  const attsim::SimulatorParams<double> p = held_field(Vec3<double>(0.01, 0.012, 0.02), Vec3<double>(0, 0, 2.0), 0.002);
  const Rods rods = rods_along({Vec3<double>(1, 0, 0), Vec3<double>(0, 1, 0)});
  const double H_m = field_magnitude(p) / kMu0;  // each rod sees H = H_m cos(ω t + φ)
  const double A = attsim::test::steady_loop_area(rods.rods[0], H_m);
  const double expected = -2.0 * rods.rods[0].volume * A / (2.0 * M_PI * 0.02);
  const double slope = spin_down_slope<Passive>(rods);
  DOUBLES_EQUAL(expected, slope, 0.01 * std::fabs(expected));
}

TEST(PassiveMagnetic, TheSpinDownCheckFailsWhenTheRodTorqueHasTheWrongSign) {
  using FlippedSet = attsim::ModelSet<double, Flipped<Rods>>;
  const attsim::SimulatorParams<double> p = held_field(Vec3<double>(0.01, 0.012, 0.02), Vec3<double>(0, 0, 2.0), 0.002);
  const Rods rods = rods_along({Vec3<double>(1, 0, 0), Vec3<double>(0, 1, 0)});
  Flipped<Rods> flipped;
  static_cast<Rods&>(flipped) = rods;
  const double A = attsim::test::steady_loop_area(rods.rods[0], field_magnitude(p) / kMu0);
  const double expected = -2.0 * rods.rods[0].volume * A / (2.0 * M_PI * 0.02);
  const double slope = spin_down_slope<FlippedSet>(flipped);
  CHECK(std::fabs(slope - expected) > 0.5 * std::fabs(expected));  // it spins up instead
}

// J = I·1 (no gyroscopic coupling): in a fixed field I ω̇ = −m |B|² ω_⊥, so |ω_⊥| = |ω_⊥(0)| e^(−t/τ) and
// ω·B̂ is constant; components are compared in the orbital (here inertial) frame.
TEST(PassiveMagnetic, EddyCurrentsDampTheRatePerpendicularToTheFieldExponentially) {
  const double I = 0.02;
  const attsim::SimulatorParams<double> p = held_field(Vec3<double>(I, I, I), Vec3<double>(0.1, 0.05, 0.2), 0.01);
  const double b = field_magnitude(p), tau = 50.0, m = I / (tau * b * b);
  Eddy eddy;
  eddy.enabled = true;
  eddy.set_isotropic(m);
  attsim::Simulator<double, Passive> sim;
  CHECK(sim.init(p, eddy) == Status::ok);
  CHECK(sim.step(10000) == Status::ok);  // 100 s = 2 τ
  const Vec3<double> w_O = sim.C_OB() * sim.omega_BN_B();  // B_O along Y
  DOUBLES_EQUAL(0.05, w_O(1), 1e-12);
  DOUBLES_EQUAL(std::hypot(0.1, 0.2) * std::exp(-100.0 / tau), std::hypot(w_O(0), w_O(2)), 1e-9);
  double e = 0.0;
  CHECK(sim.energy(e) == Status::energy_undefined);  // dissipative
  CHECK(sim.conservative_energy(e) == Status::ok);
  DOUBLES_EQUAL(kinetic(Vec3<double>(I, I, I), sim.omega_BN_B()), e, 1e-15);
}

TEST(PassiveMagnetic, TheEddyDecayCheckFailsWhenTheEddyTorqueHasTheWrongSign) {
  using FlippedSet = attsim::ModelSet<double, Flipped<Eddy>>;
  const double I = 0.02;
  const attsim::SimulatorParams<double> p = held_field(Vec3<double>(I, I, I), Vec3<double>(0.1, 0.05, 0.2), 0.01);
  const double b = field_magnitude(p), tau = 50.0;
  Flipped<Eddy> eddy;
  eddy.enabled = true;
  eddy.set_isotropic(I / (tau * b * b));
  attsim::Simulator<double, FlippedSet> sim;
  CHECK(sim.init(p, eddy) == Status::ok);
  CHECK(sim.step(10000) == Status::ok);
  const Vec3<double> w_O = sim.C_OB() * sim.omega_BN_B();
  const double expected = std::hypot(0.1, 0.2) * std::exp(-100.0 / tau);
  CHECK(std::fabs(std::hypot(w_O(0), w_O(2)) - expected) > expected);  // grows instead
}

// An anisotropic eddy tensor in the held field, J = I·1 (no gyroscopic coupling), the body spinning about
// x at ω ⊥ B: after turning by θ, B_B = b (0, cos θ, −sin θ) stays in the y–z plane and, the field being
// fixed in inertial space, dB_B/dt = −ω × B_B = ω b (0, −sin θ, −cos θ), with no x component. The torque
// is N = B_B × (M dB_B/dt) and I dω/dt = N:
//   M = diag(0, m, m): M Ḃ = m Ḃ, N = m B × (B × ω) = −m b² ω: ω = ω0 e^(−t/τ), τ = I/(m b²);
//   M = diag(m, 0, 0): M Ḃ = 0: ω = ω0;
//   M = diag(0, m, 0): M Ḃ = −m ω b sin θ ŷ, N = −m b² ω sin²θ x̂; with dθ/dt = ω, I dω/dθ = −m b² sin²θ:
//     ω(θ) = ω0 − (m b²/I)(θ/2 − sin 2θ/4).
// Each N is along x, so ω stays along x. M in the wrong place fails: M (B × Ḃ) = −b² M ω gives no
// decay, a decay, no slowing; (M B) × Ḃ agrees in the first two but gives −m b² ω cos²θ x̂ in the third,
// ω0 − (m b²/I)(θ/2 + sin 2θ/4).
namespace {
constexpr double kEddyI = 0.02;  // [kg m^2] J = I·1
constexpr double kEddyW0 = 0.2;  // [rad/s] ω(0) along body x

attsim::SimulatorParams<double> eddy_spin_about_x() {
  return held_field(Vec3<double>(kEddyI, kEddyI, kEddyI), Vec3<double>(kEddyW0, 0, 0), 0.01);
}

Eddy eddy_diag(double mx, double my, double mz) {
  Eddy eddy;
  eddy.enabled = true;
  eddy.M = Vec3<double>(mx, my, mz).asDiagonal();
  return eddy;
}
}  // namespace

TEST(PassiveMagnetic, AnEddyTensorAcrossTheSpinAxisDampsTheSpinWithTimeConstantIOverMBSquared) {
  const attsim::SimulatorParams<double> p = eddy_spin_about_x();
  const double b = field_magnitude(p), tau = 50.0, m = kEddyI / (tau * b * b);
  attsim::Simulator<double, Passive> sim;
  CHECK(sim.init(p, eddy_diag(0, m, m)) == Status::ok);
  CHECK(sim.step(10000) == Status::ok);  // 100 s = 2 τ
  const Vec3<double> w = sim.omega_BN_B();
  DOUBLES_EQUAL(kEddyW0 * std::exp(-100.0 / tau), w(0), 1e-11);
  DOUBLES_EQUAL(0.0, w(1), 1e-12);
  DOUBLES_EQUAL(0.0, w(2), 1e-12);
}

TEST(PassiveMagnetic, AnEddyTensorAlongTheSpinAxisAloneLeavesTheSpinUntouched) {
  const attsim::SimulatorParams<double> p = eddy_spin_about_x();
  const double b = field_magnitude(p), m = kEddyI / (50.0 * b * b);  // as strong as above
  attsim::Simulator<double, Passive> sim;
  CHECK(sim.init(p, eddy_diag(m, 0, 0)) == Status::ok);
  CHECK(sim.step(10000) == Status::ok);
  const Vec3<double> w = sim.omega_BN_B();
  DOUBLES_EQUAL(kEddyW0, w(0), 1e-12);
  DOUBLES_EQUAL(0.0, w(1), 1e-12);
  DOUBLES_EQUAL(0.0, w(2), 1e-12);
}

// θ is read from the attitude (body y in the orbital frame is (0, cos θ, sin θ)), unwrapped every 0.5 s.
TEST(PassiveMagnetic, AnEddyTensorAlongOneTransverseAxisSlowsTheSpinBySineSquaredOfTheTurnedAngle) {
  const attsim::SimulatorParams<double> p = eddy_spin_about_x();
  const double b = field_magnitude(p), k = 0.005, m = k * kEddyI / (b * b);  // k = m b²/I [1/s]
  attsim::Simulator<double, Passive> sim;
  CHECK(sim.init(p, eddy_diag(0, m, 0)) == Status::ok);
  double theta = 0.0, phi_prev = 0.0;
  for (int n = 0; n < 160; ++n) {  // 80 s, over two turns
    CHECK(sim.step(50) == Status::ok);
    const attsim::Mat3<double> C = sim.C_OB();
    const double phi = std::atan2(C(2, 1), C(1, 1));
    theta += std::remainder(phi - phi_prev, 2.0 * M_PI);
    phi_prev = phi;
    const Vec3<double> w = sim.omega_BN_B();
    DOUBLES_EQUAL(kEddyW0 - k * (theta / 2.0 - std::sin(2.0 * theta) / 4.0), w(0), 1e-11);
    DOUBLES_EQUAL(0.0, w(1), 1e-12);
    DOUBLES_EQUAL(0.0, w(2), 1e-12);
  }
  CHECK(theta > 4.0 * M_PI);
}

// Default B(0): the limb of the initial sign of Ḣ at the initial H. A rod along x on a body turning
// about z at +ω sees H = H_m sin(ω t) (B_B = C_BO (0, b0, 0)): Ḣ(0) > 0, so the ascending limb at H = 0,
// −B_r; turning the other way, the descending limb, +B_r. A given B(0) is used as it is.
TEST(PassiveMagnetic, TheInitialFluxDensityIsOnTheLimbOfTheInitialFieldRate) {
  Rods rods = rods_along({Vec3<double>(1, 0, 0), Vec3<double>(1, 0, 0)});
  rods.rods[1].has_initial_flux_density = true;
  rods.rods[1].initial_flux_density = 0.1;
  attsim::Simulator<double, Passive> sim;
  CHECK(sim.init(held_field(Vec3<double>(0.01, 0.01, 0.02), Vec3<double>(0, 0, 1.0), 0.01), rods) == Status::ok);
  DOUBLES_EQUAL(-0.35, sim.state_of<Rods>()[0], 1e-12);
  DOUBLES_EQUAL(0.1, sim.state_of<Rods>()[1], 0.0);
  CHECK(sim.init(held_field(Vec3<double>(0.01, 0.01, 0.02), Vec3<double>(0, 0, -1.0), 0.01), rods) == Status::ok);
  DOUBLES_EQUAL(0.35, sim.state_of<Rods>()[0], 1e-12);
  DOUBLES_EQUAL(0.0, sim.state_of<Rods>()[2], 0.0);  // not in use
}

// Whatever the step does, B stays strictly inside (−B_s, B_s); when it had to be held, held_mask says so.
// Here a rod of small coercivity and a nearly square loop on a body turning at 3 rad/s with a step that
// changes H by 14 H_c: its stages overshoot saturation, the steps stay finite and B is held.
TEST(PassiveMagnetic, TheFluxDensityStaysInsideSaturationAndAHoldIsReported) {
  Rods rods;
  rods.enabled = true;
  rods.count = 1;
  rods.rods[0] = attsim::test::rod_of(0.2, 0.72, 0.73);
  attsim::Simulator<double, Passive> sim;
  CHECK(sim.init(held_field(Vec3<double>(0.01, 0.01, 0.02), Vec3<double>(0, 0, 3.0), 0.05), rods) == Status::ok);
  const double ratio = sim.models().get<Rods>().max_step_ratio(sim.dynamics().context(sim.state(), 0.0), 0.05);
  CHECK(ratio > 10.0);
  for (int k = 0; k < 400; ++k) {
    CHECK(sim.step(1) == Status::ok);
    const double B = sim.state_of<Rods>()[0];
    CHECK(B < 0.73 && B > -0.73);
  }
  LONGS_EQUAL(1u, sim.held_mask());
}

TEST(PassiveMagnetic, InvalidRodsOrEddyTensorsAreRejectedAndChangeNothing) {
  attsim::Simulator<double, Passive> sim;
  const attsim::SimulatorParams<double> p = held_field(Vec3<double>(0.01, 0.01, 0.02), Vec3<double>(0, 0, 1.0), 0.01);
  Rods rods = rods_along({Vec3<double>(1, 0, 0)});
  CHECK(sim.init(p, rods) == Status::ok);
  CHECK(sim.step(3) == Status::ok);
  const auto before = sim.state();
  rods.rods[0].remanence = 0.8;
  CHECK(sim.init(p, rods) == Status::invalid_rod_remanence);
  Eddy eddy;
  eddy.M << 1, 2, 0, 0, 1, 0, 0, 0, 1;
  CHECK(sim.init(p, eddy) == Status::asymmetric_eddy_tensor);
  eddy.M << 1, 2, 0, 2, 1, 0, 0, 0, 1;  // eigenvalues 3, −1, 1
  CHECK(sim.init(p, eddy) == Status::indefinite_eddy_tensor);
  eddy.M << 1, 1, 0, 1, 1, 0, 0, 0, 0;  // semi-definite: eigenvalues 2, 0, 0
  CHECK(eddy.validate() == Status::ok);
  CHECK(sim.state() == before);
  LONGS_EQUAL(3u, sim.ticks());
}

// A tensor is indefinite when it has a negative eigenvalue. Each of these has one, and each has every
// leading principal minor (M_xx, the upper 2×2 determinant, det M) zero, so only the other principal
// minors can see it: diag(0, 0, −1) (eigenvalue −1, only M_zz < 0); [[0,0,1],[0,0,0],[1,0,0]]
// (eigenvalues ±1, 0; only M_xx M_zz − M_xz² < 0); and the (y, z) block [[1,2],[2,1]] (eigenvalues 3, −1;
// only M_yy M_zz − M_yz² < 0).
TEST(PassiveMagnetic, AnEddyTensorWithANegativeEigenvalueIsRefusedWhicheverPrincipalMinorShowsIt) {
  Eddy eddy;
  eddy.M << 0, 0, 0, 0, 0, 0, 0, 0, -1;
  CHECK(eddy.validate() == Status::indefinite_eddy_tensor);
  eddy.M << 0, 0, 1, 0, 0, 0, 1, 0, 0;
  CHECK(eddy.validate() == Status::indefinite_eddy_tensor);
  eddy.M << 0, 0, 0, 0, 1, 2, 0, 2, 1;
  CHECK(eddy.validate() == Status::indefinite_eddy_tensor);
  attsim::Simulator<double, Passive> sim;
  CHECK(sim.init(held_field(Vec3<double>(0.01, 0.01, 0.02), Vec3<double>(0, 0, 1.0), 0.01), eddy) ==
        Status::indefinite_eddy_tensor);
}

// Semi-definite but singular tensors have no negative eigenvalue and are valid: diag(1, 0, 0) and v vᵀ
// with v = (0.3, −0.7, 1.1) (eigenvalues |v|², 0, 0). Every minor of v vᵀ above order one is zero, which
// rounding can make a few ulps negative (on x86-64: M_yy M_zz − M_yz² and det M); the check allows for it.
TEST(PassiveMagnetic, ASingularSemiDefiniteEddyTensorIsAccepted) {
  Eddy eddy;
  eddy.M << 1, 0, 0, 0, 0, 0, 0, 0, 0;
  CHECK(eddy.validate() == Status::ok);
  const Vec3<double> v(0.3, -0.7, 1.1);
  eddy.M = v * v.transpose();
  CHECK(eddy.validate() == Status::ok);
}

// Rods with the same axis, loop and initial flux density follow one B(t) and are evaluated once for the
// group (torques/hysteresis_rods.hpp). Physically two such rods are one rod of their total volume: a
// tumbling body turns the same with either, and both rods of the pair keep the single rod's state.
TEST(PassiveMagnetic, TwoIdenticalRodsActAsOneRodOfTheirTotalVolume) {
  const attsim::SimulatorParams<double> p =
      held_field(Vec3<double>(0.01, 0.012, 0.02), Vec3<double>(0.4, 0.9, 2.0), 0.002);
  Rods pair = rods_along({Vec3<double>(0, 1, 0), Vec3<double>(1, 0, 0), Vec3<double>(0, 1, 0)});
  pair.rods[2].volume = 3e-7;  // volumes may differ: the pair carries 8e-7 m³ along y
  Rods single = rods_along({Vec3<double>(0, 1, 0), Vec3<double>(1, 0, 0)});
  single.rods[0].volume = 8e-7;
  attsim::Simulator<double, Passive> a, b;
  CHECK(a.init(p, pair) == Status::ok);
  CHECK(b.init(p, single) == Status::ok);
  CHECK(a.step(20000) == Status::ok);  // 40 s, about 13 turns
  CHECK(b.step(20000) == Status::ok);
  const double* Ba = a.state_of<Rods>();
  const double* Bb = b.state_of<Rods>();
  DOUBLES_EQUAL(Ba[0], Ba[2], 0.0);
  DOUBLES_EQUAL(Bb[0], Ba[0], 1e-9 * 0.73);
  DOUBLES_EQUAL(Bb[1], Ba[1], 1e-9 * 0.73);
  // The rods' torque matters here: the body's rate has moved by far more than the tolerance.
  CHECK((a.omega_BN_B() - p.omega_BN_B).norm() > 1e-3);
  CHECK((a.omega_BN_B() - b.omega_BN_B()).norm() < 1e-10);
  CHECK((a.q_OB() - b.q_OB()).norm() < 1e-10);
}

// Rods that differ in their start, their loop or their axis follow their own B(t): the same rods given
// in the other order turn the body the same, and each keeps its own state (a set that evaluated such
// rods as one group would take the first rod's start or loop for both, and the order would matter).
TEST(PassiveMagnetic, RodsThatDifferInStartLoopOrAxisEachFollowTheirOwnLoop) {
  const attsim::SimulatorParams<double> p =
      held_field(Vec3<double>(0.01, 0.012, 0.02), Vec3<double>(0.4, 0.9, 2.0), 0.002);
  for (int variant = 0; variant < 3; ++variant) {
    Rods forward = rods_along({Vec3<double>(0, 1, 0), Vec3<double>(0, 1, 0)});
    attsim::HysteresisRod<double>& second = forward.rods[1];
    if (variant == 0) {
      forward.rods[0].has_initial_flux_density = second.has_initial_flux_density = true;
      forward.rods[0].initial_flux_density = 0.3;
      second.initial_flux_density = -0.3;
    } else if (variant == 1) {
      second.coercivity = 3.0;
    } else {
      second.axis_B = Vec3<double>(0, -1, 0);
    }
    Rods reversed = forward;
    reversed.rods[0] = forward.rods[1];
    reversed.rods[1] = forward.rods[0];
    attsim::Simulator<double, Passive> a, b;
    CHECK(a.init(p, forward) == Status::ok);
    CHECK(b.init(p, reversed) == Status::ok);
    const double* Ba = a.state_of<Rods>();
    const double* Bb = b.state_of<Rods>();
    CHECK(a.step(50) == Status::ok);  // before the two loops forget different starts (variant 0)
    CHECK(std::fabs(Ba[0] - Ba[1]) > 1e-3);
    CHECK(a.step(19950) == Status::ok);
    CHECK(b.step(20000) == Status::ok);
    DOUBLES_EQUAL(Ba[0], Bb[1], 1e-9);
    DOUBLES_EQUAL(Ba[1], Bb[0], 1e-9);
    CHECK((a.omega_BN_B() - b.omega_BN_B()).norm() < 1e-10);
  }
}
