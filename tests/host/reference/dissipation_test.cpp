// dissipation_test.cpp — the reference's hysteresis rods and eddy currents against published loop areas,
// closed forms and the energy balance.
//
// Loop areas: Gerhardt & Palo, Acta Astronautica 127 (2016), Table 2, for H = 20 sin(2π t) A/m. Spin-down:
// a body spinning about its major axis perpendicular to a fixed field, with n rods in the spin plane,
// loses n V A per turn (A the steady loop area at the field's H amplitude), so ω falls linearly at
// n V A/(2π I). Eddy currents with M = m I in a fixed field: the rate perpendicular to B decays as
// exp(−m |B|² t / I), the parallel rate stays. Work: with the field fixed in inertial space,
// d(½ ωᵀJω)/dt = Σ V B_k Ḣ_k (the torque of a rod does work m·Ḃ_B).
#include <cmath>
#include <vector>

#include "reference/reference_model.hpp"
#include "reference/reference_propagator.hpp"
#include "reference/rod_loop.hpp"

#include "CppUTest/TestHarness.h"

namespace ref = attsim::host::reference;
using ref::Real;

namespace {

constexpr Real pi = 3.14159265358979323846264338327950288L;

ref::ReferenceRod<Real> rod(Real Hc, Real Br, Real Bs, ref::Vec<Real> axis = {1, 0, 0}, Real V = 1) {
  return ref::ReferenceRod<Real>::make(axis, V, Hc, Br, Bs);
}

/// ∫ over [−H0, H0] of (descending − ascending limb) dH [J/m³], from ∫ atan x dx = x atan x − ½ ln(1 + x²).
Real area_between_limbs(const ref::ReferenceRod<Real>& r, Real H0) {
  const auto F = [](Real x) { return x * std::atan(x) - Real(0.5) * std::log1p(x * x); };
  const auto G = [&](Real H) { return F(r.p * (H + r.Hc)) - F(r.p * (H - r.Hc)); };
  return (2 * r.Bs / pi) / r.p * (G(H0) - G(-H0));
}

/// A model whose orbital frame is inertial (ω0 = 0) with the field B0 along Y: a fixed field.
ref::ReferenceModel<Real> fixed_field_model(Real B0, ref::Vec<Real> J) {
  ref::ReferenceModel<Real> m;
  m.J = J;
  m.omega0 = 0;
  m.field_scale = B0;
  m.sin_i = 0;
  m.cos_i = 1;
  m.rate_scale = 1;
  return m;
}

/// Identity attitude with the given absolute rate (scaled by the model's rate_scale).
ref::State<Real> state_with_rate(const ref::ReferenceModel<Real>& m, ref::Vec<Real> w) {
  ref::State<Real> s{};
  s[0] = s[4] = s[8] = 1;
  for (std::size_t i = 0; i < 3; ++i) s[9 + i] = w[i] / m.rate_scale;
  return s;
}

}  // namespace

TEST_GROUP(ReferenceHysteresisRod){};

TEST(ReferenceHysteresisRod, LimbsCrossZeroAtTheCoercivityPassTheRemanenceAtZeroAndTendToSaturation) {
  const auto r = rod(1.59L, 0.35L, 0.73L);
  DOUBLES_EQUAL(0.0, double(r.limb(r.Hc, true)), 1e-18);
  DOUBLES_EQUAL(0.0, double(r.limb(-r.Hc, false)), 1e-18);
  DOUBLES_EQUAL(-0.35, double(r.limb(0, true)), 1e-15);
  DOUBLES_EQUAL(0.35, double(r.limb(0, false)), 1e-15);
  DOUBLES_EQUAL(0.73, double(r.limb(1e9L, true)), 1e-8);
  DOUBLES_EQUAL(-0.73, double(r.limb(-1e9L, false)), 1e-8);
}

TEST(ReferenceHysteresisRod, OnTheActiveLimbTheFluxFollowsItsSlopeAndJustAfterAReversalItDoesNotMove) {
  const auto r = rod(1.59L, 0.35L, 0.73L);
  for (Real H : {-30.0L, -2.0L, 0.0L, 1.0L, 4.0L, 25.0L}) {
    const Real h = 1e-4L;  // central difference of the limb, O(h²) accurate
    const Real slope_up = (r.limb(H + h, true) - r.limb(H - h, true)) / (2 * h);
    const Real slope_down = (r.limb(H + h, false) - r.limb(H - h, false)) / (2 * h);
    DOUBLES_EQUAL(double(slope_up * 3), double(r.flux_rate(r.limb(H, true), H, 3)), 1e-7 * double(slope_up * 3));
    DOUBLES_EQUAL(double(-slope_down * 2), double(r.flux_rate(r.limb(H, false), H, -2)), 1e-7 * double(slope_down * 2));
    // On the descending limb with H rising (a reversal just happened), and the converse: no change.
    DOUBLES_EQUAL(0.0, double(r.flux_rate(r.limb(H, false), H, 3)), 1e-15);
    DOUBLES_EQUAL(0.0, double(r.flux_rate(r.limb(H, true), H, -3)), 1e-15);
  }
}

TEST(ReferenceHysteresisRod, SteadyLoopAreasMatchGerhardtAndPalo2016TableTwoWithinFivePercent) {
  const auto a = rod(1.59L, 0.35L, 0.73L);
  const auto b = rod(0.3381L, 6.0618e-4L, 0.3L);
  const Real area_a = ref::steady_loop_area(a, 20, 4), area_b = ref::steady_loop_area(b, 20, 4);
  UT_PRINT(StringFromFormat("measured: loop areas %.4f J/m^3 (table 4.312), %.5f J/m^3 (table 0.0448)",
                            double(area_a), double(area_b)).asCharString());
  DOUBLES_EQUAL(4.312, double(area_a), 0.05 * 4.312);
  DOUBLES_EQUAL(0.0448, double(area_b), 0.05 * 0.0448);
  // A minor-loop model encloses less than the region between the two limbs.
  CHECK(area_a < area_between_limbs(a, 20));
  CHECK(area_b < area_between_limbs(b, 20));
  // Steady: the next cycle encloses the same area.
  DOUBLES_EQUAL(double(area_a), double(ref::steady_loop_area(a, 20, 5)), 1e-6 * double(area_a));
}

TEST(ReferenceHysteresisRod, KeepsTheFluxInsideSaturationWhenDrivenFarBeyondIt) {
  const auto r = rod(1.59L, 0.35L, 0.73L);
  const Real area = ref::steady_loop_area(r, 1e4L, 2);  // H0 = 10^4 A/m, 6000 H_c: deep in saturation
  CHECK(std::isfinite(double(area)));
  // The loop is then the whole region between the limbs, close to 4 B_s H_c... and no larger.
  CHECK(area < area_between_limbs(r, 1e4L) * 1.0001L);
  CHECK(area > area_between_limbs(r, 1e4L) * 0.99L);
}

TEST_GROUP(ReferenceDissipation){};

TEST(ReferenceDissipation, InAFixedFieldTheKineticEnergyChangesAtTheRodsWorkRate) {
  const Real B0 = 3e-5L;
  ref::ReferenceModel<Real> m = fixed_field_model(B0, {0.01L, 0.02L, 0.025L});
  m.add_rod(rod(12, 0.004L, 0.025L, {1, 0.2L, 0}, 7.5e-8L));
  m.add_rod(rod(1.59L, 0.35L, 0.73L, {0, 1, -0.3L}, 2e-8L));
  ref::State<Real> s = state_with_rate(m, {0.1L, -0.2L, 0.05L});
  // A tilted attitude and fluxes off the limbs.
  const Real c = std::cos(0.7L), d = std::sin(0.7L);
  s[0] = c; s[2] = d; s[6] = -d; s[8] = c;
  s[12] = 0.3L;
  s[13] = -0.6L;
  ref::State<Real> ds{};
  m(s, ds, 0);
  const ref::Vec<Real> w = m.rate(s);
  Real dT = 0;
  for (std::size_t i = 0; i < 3; ++i) dT += m.J[i] * w[i] * ds[9 + i] * m.rate_scale;
  ref::Vec<Real> B_B{}, B_dot{};
  m.field_in_body(s, 0, B_B, B_dot);
  Real work = 0;
  for (std::size_t k = 0; k < m.n_rods; ++k) work += m.rods[k].volume * m.rod_flux(s, k) * m.rods[k].along(B_dot);
  CHECK(std::fabs(double(work)) > 1e-12);
  DOUBLES_EQUAL(double(work), double(dT), 1e-12 * std::fabs(double(work)));
}

TEST(ReferenceDissipation, TwoRodsInTheSpinPlaneSlowAMajorAxisSpinLinearlyAtNVAOverTwoPiI) {
  const Real B0 = 3e-5L, I = 0.02565L, V = 7.5e-8L, w0 = 1;
  ref::ReferenceModel<Real> m = fixed_field_model(B0, {0.00551L, 0.02552L, I});
  const auto r = rod(12, 0.004L, 0.025L, {1, 0, 0}, V);
  m.add_rod(r);
  m.add_rod(rod(12, 0.004L, 0.025L, {0, 1, 0}, V));
  ref::State<Real> s0 = state_with_rate(m, {0, 0, w0});
  m.set_initial_flux(s0, {}, {});
  const Real H0 = B0 / ref::mu0<Real>();
  const Real A = ref::steady_loop_area(r, H0, 4);
  const Real expected = 2 * V * A / (2 * pi * I);  // [rad/s²]
  // Whole turns apart, after the first turns (the rods settle onto their steady loop).
  const Real turn = 2 * pi / w0;
  const std::vector<Real> t = {0, 10 * turn, 110 * turn};
  ref::ReferenceOptions o;
  o.tolerance = 1e-14L;
  const ref::ReferenceRun run = ref::propagate_reference(m, s0, 0, t, o);
  const Real rate = (run.samples[1].omega_BN_B(2) - run.samples[2].omega_BN_B(2)) / (t[2] - t[1]);
  UT_PRINT(StringFromFormat("measured: spin-down %.6e rad/s^2, n V A/(2 pi I) = %.6e", double(rate),
                            double(expected)).asCharString());
  DOUBLES_EQUAL(double(expected), double(rate), 0.01 * double(expected));
  CHECK(!run.energy_defined);
}

TEST(ReferenceDissipation, EddyCurrentsDampThePerpendicularRateExponentiallyAndLeaveTheParallelOne) {
  // M = k I [S m^4] with k large enough for a time constant I/(k B0²) of 100 s (a real shell's is days).
  const Real B0 = 4e-5L, I = 0.02L, k = 1.25e5L;
  ref::ReferenceModel<Real> m = fixed_field_model(B0, {I, I, I});
  m.eddy = true;
  m.M_eddy = {{{k, 0, 0}, {0, k, 0}, {0, 0, k}}};
  const ref::State<Real> s0 = state_with_rate(m, {0.3L, 0.1L, -0.2L});  // field along body y
  const Real tc = I / (k * B0 * B0);
  const ref::ReferenceRun run = ref::propagate_reference(m, s0, 0, {0, tc, 3 * tc});
  for (const auto& smp : run.samples) {
    // Body components of the field: C_OB row Y (field along orbital Y).
    const attsim::Vec3<Real> e = smp.C_OB.row(1).transpose();
    const Real parallel = smp.omega_BN_B.dot(e);
    const Real perpendicular = (smp.omega_BN_B - parallel * e).norm();
    DOUBLES_EQUAL(0.1, double(parallel), 1e-12);
    DOUBLES_EQUAL(double(std::hypot(0.3L, 0.2L) * std::exp(-smp.t / tc)), double(perpendicular), 1e-11);
  }
}
