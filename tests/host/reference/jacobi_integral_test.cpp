// jacobi_integral_test.cpp — the reference keeps the Jacobi integral E (docs/model.md §5) with all torques on.
//
// On an equatorial orbit the field is constant in the orbital frame, and E = ½ ω_relᵀ J ω_rel
// + (3/2) ω0² Ẑ_BᵀJẐ_B − ½ ω0² Ŷ_BᵀJŶ_B − m·B − ½ BᵀKB + Q r_cp·X̂_B is a first integral of the
// equations the reference integrates. Its conservation checks the reference's torques against their
// potentials (a torque of the wrong sign or a wrong factor would make E drift) and its integration.
#include <cmath>
#include <vector>

#include "default_satellite.hpp"
#include "reference/reference_propagator.hpp"

#include "CppUTest/TestHarness.h"

using attsim::host::reference::ReferenceOptions;
using attsim::host::reference::ReferenceRun;
using attsim::host::reference::Real;
using attsim::host::reference::propagate_reference;

TEST_GROUP(ReferenceJacobiIntegral){};

TEST(ReferenceJacobiIntegral, IsConservedTo1e14WithEveryTorqueOnAnEquatorialOrbit) {
  attsim::SimulatorParams<double> p = attsim::host::default_satellite<double>();
  // Triaxial, and every torque with components on all axes, so that no term vanishes by symmetry.
  p.inertia = attsim::Vec3<double>(0.03, 0.025, 0.008);
  p.magnet.m_B = attsim::Vec3<double>(0.01, -0.02, 0.05);
  attsim::make_shell<double>(300.0, attsim::Vec3<double>(0.2, 0.1, 1.0), p.shell);
  p.aero.r_cp_B = attsim::Vec3<double>(0.02, -0.01, 0.03);
  p.aero.force = 3e-6;
  std::vector<Real> t;
  for (int k = 0; k <= 120; ++k) t.push_back(Real(100 * k));  // two orbits
  ReferenceOptions o;
  o.tolerance = 1e-18L;
  const ReferenceRun run = propagate_reference(p, t, o);
  CHECK(run.energy_defined);
  const Real E0 = run.samples.front().energy;
  Real worst = 0;
  for (const auto& s : run.samples) worst = std::fmax(worst, std::fabs((s.energy - E0) / E0));
  UT_PRINT(StringFromFormat("measured: max relative drift of E %.3e", double(worst)).asCharString());
  DOUBLES_EQUAL(0.0, double(worst), 1e-14);
  // Guard: the kinetic and potential parts exchange far more than that, so E's constancy is not trivial.
  const auto kinetic = [&](const attsim::host::reference::ReferenceSample& s) {
    const attsim::Vec3<Real> Y = s.C_OB.row(1).transpose();
    const attsim::Vec3<Real> w = s.omega_BN_B - Real(p.orbit.rate()) * Y;
    return 0.5L * w.dot(p.inertia.cast<Real>().cwiseProduct(w));
  };
  Real kmax = 0;
  for (const auto& s : run.samples) kmax = std::fmax(kmax, kinetic(s));
  CHECK(double(kmax / std::fabs(E0)) > 1e-2);
}

TEST(ReferenceJacobiIntegral, IsReportedUndefinedOnAnInclinedOrbitWithAMagnet) {
  attsim::SimulatorParams<double> p = attsim::host::default_satellite<double>();
  p.orbit.inclination = 0.9;
  const ReferenceRun run = propagate_reference(p, {0.0L, 100.0L});
  CHECK(!run.energy_defined);
}
