// igrf_field_test.cpp — IGRF-14 as the dynamics' field policy (field/igrf_field.hpp), against:
//   the aligned dipole: degree 1 with g11 = h11 = 0 is DipoleField's B_O (docs/model.md §4) for any Ω,
//     epoch and Earth angle, to rounding;
//   the frames written the classical way: r_I from (Ω, i, u), r_E = R3(θ) r_I, O from r_I × v_I;
//   the rate: a Richardson-extrapolated central difference of the policy's own B_O(t);
//   the ERA's closed form at J2000 and one day later;
//   the simulator: the epoch refused outside 1900–2030, the field read out in body axes, energy undefined.
#include <cmath>
#include <limits>

#include "attsim/field/dipole_field.hpp"
#include "attsim/field/igrf_field.hpp"
#include "attsim/sim/passive_magnetic_models.hpp"
#include "attsim/sim/simulator.hpp"
#include "support/random_attitude.hpp"

#include "CppUTest/TestHarness.h"

using attsim::IgrfField;
using attsim::IgrfFieldParams;
using attsim::Status;
using attsim::Vec3;

namespace {

constexpr double kOmegaE = 7.2921151467069799e-5;  // [rad/s] 2π · 1.00273781191135448 / 86400

attsim::CircularOrbit<double> orbit_of(double radius, double inclination) {
  attsim::CircularOrbit<double> o;
  o.radius = radius;
  o.inclination = inclination;
  return o;
}

/// R3(a) v: components in a frame turned by a about the common third axis.
Vec3<double> r3(double a, const Vec3<double>& v) {
  return Vec3<double>(std::cos(a) * v(0) + std::sin(a) * v(1), -std::sin(a) * v(0) + std::cos(a) * v(1), v(2));
}

/// A random node Ω [rad], epoch in [first_epoch, 2030] [yr] and Earth angle at it [rad], drawn in that order.
IgrfFieldParams<double> random_placement(attsim::test::Random& rng, double first_epoch) {
  IgrfFieldParams<double> p;
  p.raan = rng.uniform(0.0, 6.0);
  p.epoch = rng.uniform(first_epoch, 2030.0);
  p.era_at_epoch = rng.uniform(0.0, 6.0);
  return p;
}

}  // namespace

TEST_GROUP(IgrfField){};

TEST(IgrfField, DegreeOneAxialIsTheAlignedDipoleForAnyNodeEpochAndEarthAngle) {
  attsim::test::Random rng(15);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double R = rng.uniform(6.6e6, 8.0e6), inc = rng.uniform(0.0, M_PI);
    IgrfFieldParams<double> p;
    p.raan = rng.uniform(-M_PI, M_PI);
    p.epoch = rng.uniform(1900.0, 2030.0);
    p.era_at_epoch = rng.uniform(0.0, 2.0 * M_PI);
    CHECK(p.validate() == Status::ok);
    IgrfField<double, 1> f;
    f.set(p, orbit_of(R, inc));
    CHECK(f.model().set_coefficient(1, 1, 0.0, 0.0));
    attsim::DipoleFieldParams<double> d;
    d.equatorial = -f.model().g_nT(1, 0) * 1e-9;
    d.reference_radius = 6371200.0;
    const attsim::DipoleField<double> dipole(d, R, inc);
    const double u = rng.uniform(-50.0, 50.0), t = rng.uniform(0.0, 1e5);
    const Vec3<double> a = f.orbital(u, t), b = dipole.orbital(u);
    worst = std::fmax(worst, (a - b).norm() / dipole.magnitude_scale());
  }
  DOUBLES_EQUAL(0.0, worst, 1e-14);  // a few ulps of the field's scale
}

TEST(IgrfField, PositionAndFieldMatchTheClassicalInertialChain) {
  attsim::test::Random rng(16);
  for (int k = 0; k < 100; ++k) {
    const double R = rng.uniform(6.7e6, 7.5e6), inc = rng.uniform(0.0, M_PI);
    auto orbit = orbit_of(R, inc);
    IgrfFieldParams<double> p;
    p.raan = rng.uniform(0.0, 2.0 * M_PI);
    p.epoch = rng.uniform(2000.0, 2030.0);
    p.era_at_epoch = rng.uniform(0.0, 2.0 * M_PI);
    IgrfField<double, 13> f;
    f.set(p, orbit);
    const double u = rng.uniform(-10.0, 10.0), t = rng.uniform(0.0, 2e5);
    // Inertial position and velocity direction from the orbital elements (Ω, i, u).
    const double cO = std::cos(p.raan), sO = std::sin(p.raan), ci = std::cos(inc), si = std::sin(inc);
    const double cu = std::cos(u), su = std::sin(u);
    const Vec3<double> r_I = R * Vec3<double>(cO * cu - sO * su * ci, sO * cu + cO * su * ci, su * si);
    const Vec3<double> v_I(-cO * su - sO * cu * ci, -sO * su + cO * cu * ci, cu * si);
    const double theta = p.era_at_epoch + kOmegaE * t;
    const Vec3<double> r_E = r3(theta, r_I);
    CHECK((f.position_earth_fixed(u, t) - r_E).norm() < 1e-8 * R);
    // O from the inertial state; the model evaluated where the policy says the satellite is.
    const Vec3<double> Z = r_I.normalized(), Y = r_I.cross(v_I).normalized(), X = Y.cross(Z);
    const Vec3<double> B_I = r3(-theta, f.model().earth_fixed(r_E));
    const Vec3<double> expected(X.dot(B_I), Y.dot(B_I), Z.dot(B_I));
    CHECK((f.orbital(u, t) - expected).norm() < 1e-9 * B_I.norm());
  }
}

TEST(IgrfField, RateIsTheTimeDerivativeOfTheOrbitalComponents) {
  attsim::test::Random rng(17);
  double worst = 0.0;
  for (int k = 0; k < 100; ++k) {
    const double R = rng.uniform(6.7e6, 7.5e6), inc = rng.uniform(0.0, M_PI);
    const auto orbit = orbit_of(R, inc);
    const double w0 = orbit.rate();
    IgrfFieldParams<double> p;
    p.raan = rng.uniform(0.0, 2.0 * M_PI);
    p.epoch = rng.uniform(1990.0, 2030.0);
    p.era_at_epoch = rng.uniform(0.0, 2.0 * M_PI);
    IgrfField<double, 13> f;
    f.set(p, orbit);
    const double u0 = rng.uniform(-M_PI, M_PI), t = rng.uniform(0.0, 1e4);
    const auto B = [&](double s) { return f.orbital(u0 + w0 * s, s); };
    // Richardson: (4 D(h/2) − D(h)) / 3 with D(h) the central difference, O(h⁴) ≈ (13 ω0 h)⁴ / 30.
    const double h = 2.0;
    const Vec3<double> d1 = (B(t + h) - B(t - h)) / (2.0 * h), d2 = (B(t + h / 2) - B(t - h / 2)) / h;
    const Vec3<double> fd = (4.0 * d2 - d1) / 3.0;
    Vec3<double> B_O, dB_O;
    f.orbital_and_rate(u0 + w0 * t, t, w0, B_O, dB_O);
    CHECK((B_O - B(t)).norm() == 0.0);
    worst = std::fmax(worst, (dB_O - fd).norm() / (w0 * B_O.norm()));
  }
  DOUBLES_EQUAL(0.0, worst, 1e-7);
}

TEST(IgrfField, ARepeatedCallGivesAFreshPolicysValueAndSeesChangedCoefficients) {
  attsim::test::Random rng(20);
  for (int k = 0; k < 20; ++k) {
    const auto orbit = orbit_of(rng.uniform(6.7e6, 7.5e6), rng.uniform(0.0, M_PI));
    IgrfFieldParams<double> p = random_placement(rng, 1990.0);
    IgrfField<double, 13> f, fresh;
    f.set(p, orbit);
    fresh.set(p, orbit);
    const double w0 = orbit.rate(), t = rng.uniform(0.0, 1e4), u = w0 * t;
    const Vec3<double> first = f.orbital(u, t);
    CHECK(f.orbital(u, t) == first);
    IgrfField<double, 13> other = fresh;  // each value below from a policy that never saw (u, t)
    CHECK(other.orbital(u, t) == first);
    // The rate after a call that formed none, and the field again after it.
    Vec3<double> B, dB, B_fresh, dB_fresh;
    f.orbital_and_rate(u, t, w0, B, dB);
    other = fresh;
    other.orbital_and_rate(u, t, w0, B_fresh, dB_fresh);
    CHECK(B == B_fresh && dB == dB_fresh && dB.norm() > 0.0);
    CHECK(f.orbital(u, t) == first);
    // Another time is another value; a coefficient changed through model() is seen at the same (u, t).
    CHECK(!(f.orbital(u, t + 1.0) == first));
    f.orbital(u, t);
    CHECK(f.model().set_coefficient(1, 0, 0.0, 0.0));
    other = fresh;
    CHECK(other.model().set_coefficient(1, 0, 0.0, 0.0));
    const Vec3<double> changed = f.orbital(u, t);
    CHECK(changed == other.orbital(u, t) && (changed - first).norm() > 0.5 * first.norm());
    f.set(p, orbit);  // set() forms the coefficients again
    CHECK(f.orbital(u, t) == first);
  }
}

TEST(IgrfField, EarthRotationAngleAtJ2000AndOneDayLater) {
  DOUBLES_EQUAL(2.0 * M_PI * 0.7790572732640, attsim::earth_rotation_angle<double>(0, 0.0), 1e-15);
  // One UT1 day later the Earth has turned 1.00273781191135448 turns.
  DOUBLES_EQUAL(2.0 * M_PI * (0.7790572732640 + 0.00273781191135448),
                attsim::earth_rotation_angle<double>(1, 0.0), 1e-12);
  // 2026-01-01 00:00 UT1 = J2000 + 9496.5 d, split as (9496, 0.5) or (9497, −0.5): the same angle.
  DOUBLES_EQUAL(attsim::earth_rotation_angle<double>(9496, 0.5), attsim::earth_rotation_angle<double>(9497, -0.5),
                1e-12);
  const double turns = 0.7790572732640 + 1.00273781191135448 * 9496.5;
  DOUBLES_EQUAL(2.0 * M_PI * (turns - std::floor(turns)), attsim::earth_rotation_angle<double>(9496, 0.5), 1e-9);
  DOUBLES_EQUAL(kOmegaE, attsim::earth_rotation_rate<double>, 1e-20);
  DOUBLES_EQUAL(2.0 * M_PI * 1.00273781191135448 / 86400.0, kOmegaE, 1e-18);
}

TEST_GROUP(IgrfSimulator){};

namespace {
using IgrfSim = attsim::Simulator<double, attsim::StandardModels<double>, IgrfField<double, 13>>;

attsim::SimulatorParams<double> inclined() {
  attsim::SimulatorParams<double> p;
  p.orbit.inclination = 51.6 * M_PI / 180.0;
  p.magnet.enabled = true;
  p.magnet.m_B = Vec3<double>(0.0, 0.0, 0.3);
  p.q_OB = attsim::Vec4<double>(0.9, 0.1, -0.3, 0.2);
  return p;
}
}  // namespace

TEST(IgrfSimulator, RefusesAnEpochOutsideTheModelAndChangesNothing) {
  IgrfSim sim;
  IgrfFieldParams<double> f;
  f.epoch = 2030.5;
  CHECK(sim.init(inclined(), f) == Status::epoch_out_of_range);
  CHECK(!sim.initialised());
  f.epoch = 1899.9;
  CHECK(sim.init(inclined(), f) == Status::epoch_out_of_range);
  f.epoch = 2026.0;
  f.raan = std::numeric_limits<double>::quiet_NaN();
  CHECK(sim.init(inclined(), f) == Status::non_finite_parameter);
  CHECK(!sim.initialised());
}

TEST(IgrfSimulator, BodyFieldIsTheOrbitalFieldTurnedIntoBodyAxesAndEnergyIsUndefined) {
  IgrfSim sim;
  IgrfFieldParams<double> f;
  f.raan = 1.1;
  f.epoch = 2026.25;
  f.era_at_epoch = 0.4;
  const auto p = inclined();
  CHECK(sim.init(p, f) == Status::ok);
  CHECK(sim.step(600) == Status::ok);
  IgrfField<double, 13> field;
  field.set(f, p.orbit);
  const double t = sim.time();
  const Vec3<double> B_O = field.orbital(p.orbit.arg_latitude0 + p.orbit.rate() * t, t);
  CHECK((sim.field_body() - sim.C_OB().transpose() * B_O).norm() < 1e-15 * B_O.norm() + 1e-22);
  double e = 0.0;
  CHECK(sim.energy(e) == Status::energy_undefined);
}

TEST(IgrfSimulator, RodsAndEddyCurrentsRunOnTheIgrfFieldRate) {
  using Passive = attsim::PassiveMagneticModels<double>;
  attsim::Simulator<double, Passive, IgrfField<double, 13>> sim;
  attsim::EddyCurrentDamping<double> eddy;
  eddy.enabled = true;
  eddy.set_isotropic(1e3);
  IgrfFieldParams<double> f;
  f.epoch = 2026.0;
  auto p = inclined();
  p.omega_BN_B = Vec3<double>(0.02, -0.01, 0.03);
  CHECK(sim.init(p, eddy, f) == Status::ok);
  CHECK(sim.step(100) == Status::ok);
  // dB_B/dt in the context against a difference of the body field of the stored state at t ± δ.
  const auto& sys = sim.dynamics();
  const double t = sim.time(), d = 1e-3;
  const auto c = sys.context(sim.state(), t);
  const Vec3<double> fd_O = (sys.field.orbital(sys.arg_latitude0 + sys.omega0 * (t + d), t + d) -
                             sys.field.orbital(sys.arg_latitude0 + sys.omega0 * (t - d), t - d)) / (2.0 * d);
  // The state held fixed, the body turns relative to O at ω_BO: dB_B/dt = C_OBᵀ dB_O/dt − ω_BO × B_B.
  const Vec3<double> expected = sim.C_OB().transpose() * fd_O - c.omega_BO_B.cross(c.B_B);
  CHECK((c.dB_B_dt - expected).norm() < 1e-6 * (sys.omega0 * c.B_B.norm()));
}

TEST(IgrfField, MaxDegreeTruncatesToTheLowerDegreeModel) {
  attsim::test::Random rng(18);
  for (int k = 0; k < 50; ++k) {
    const auto orbit = orbit_of(rng.uniform(6.7e6, 7.5e6), rng.uniform(0.0, M_PI));
    IgrfFieldParams<double> p = random_placement(rng, 1950.0);
    IgrfField<double, 4> low;
    low.set(p, orbit);
    p.max_degree = 4;
    IgrfField<double, 13> high;
    high.set(p, orbit);
    const double u = rng.uniform(-4.0, 4.0), t = rng.uniform(0.0, 1e5);
    const Vec3<double> a = low.orbital(u, t), b = high.orbital(u, t);
    CHECK((a - b).norm() <= 1e-15 * a.norm());
  }
}

TEST(IgrfField, FloatFollowsDoubleToItsPrecision) {
  attsim::test::Random rng(19);
  double worst_B = 0.0, worst_rate = 0.0;
  for (int k = 0; k < 100; ++k) {
    const auto orbit = orbit_of(rng.uniform(6.7e6, 7.5e6), rng.uniform(0.0, M_PI));
    IgrfFieldParams<double> p = random_placement(rng, 1990.0);
    attsim::CircularOrbit<float> orbit_f;
    orbit_f.radius = float(orbit.radius);
    orbit_f.inclination = float(orbit.inclination);
    IgrfFieldParams<float> pf;
    pf.raan = float(p.raan), pf.epoch = float(p.epoch), pf.era_at_epoch = float(p.era_at_epoch);
    IgrfField<float, 13> f;
    f.set(pf, orbit_f);
    // The same inputs as float sees them (rounded once), t up to a day.
    const double w0 = double(orbit_f.rate()), u = double(float(rng.uniform(-3.0, 3.0)));
    const double t = double(float(rng.uniform(0.0, 86400.0)));
    Vec3<double> B, dB;
    attsim::Vec3<float> Bf, dBf;
    IgrfFieldParams<double> pd;
    pd.raan = double(pf.raan), pd.epoch = double(pf.epoch), pd.era_at_epoch = double(pf.era_at_epoch);
    IgrfField<double, 13> d;
    d.set(pd, orbit_of(double(orbit_f.radius), double(orbit_f.inclination)));
    d.orbital_and_rate(u, t, w0, B, dB);
    f.orbital_and_rate(float(u), float(t), float(w0), Bf, dBf);
    worst_B = std::fmax(worst_B, (Bf.cast<double>() - B).norm());
    worst_rate = std::fmax(worst_rate, (dBf.cast<double>() - dB).norm() / (w0 * B.norm()));
  }
  UT_PRINT(StringFromFormat("measured: float B_O within %.3g nT, dB_O/dt within %.3g of w0 |B|", worst_B * 1e9, worst_rate)
               .asCharString());
  // float: ~1e-6 of |B| from the angles' rounding (t up to 86400 s: θ to 4e-7 rad) and the recursion.
  CHECK(worst_B < 0.5e-9);  // 0.5 nT, the float model's documented accuracy
  CHECK(worst_rate < 1e-2);
}
