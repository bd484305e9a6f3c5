// sign_sensitivity_test.cpp — the Jacobi-integral check is sharp enough to catch a torque with the
// wrong sign: each model, negated inside an otherwise correct right-hand side, breaks conservation.
#include <cmath>

#include "attsim/dynamics/jacobi_integral.hpp"
#include "attsim/dynamics/model_set.hpp"
#include "attsim/integrators/rk4.hpp"
#include "attsim/sim/simulator.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Vec3;

namespace {
// A torque model with its torque sign flipped but its potential kept: a plausible coding slip.
template <typename Model> struct Flipped : Model {
  template <typename T> Vec3<T> torque(const attsim::TorqueContext<T>& c) const noexcept { return -Model::torque(c); }
};

template <typename T> using GG = attsim::GravityGradient<T>;
template <typename T> using PD = attsim::PermanentDipole<T>;
template <typename T> using IM = attsim::InducedMagnetization<T>;
template <typename T> using AD = attsim::AerodynamicDrag<T>;

// Relative Jacobi drift over 3 orbits of a torque set with the given models, in the default-like case.
template <typename Set> double relative_drift() {
  attsim::AttitudeDynamics<double, Set> d;
  attsim::CircularOrbit<double> orbit;
  orbit.radius = 6878137.0;
  d.set_orbit(Vec3<double>(0.03, 0.025, 0.006), orbit, attsim::DipoleFieldParams<double>{});
  auto& [gg, magnet, shell, aero] = d.torques.models;
  gg.enabled = true;
  magnet.enabled = true;
  magnet.m_B = Vec3<double>(0.0, 0.002, 0.01);
  attsim::make_shell<double>(200.0, Vec3<double>(0, 0.3, 1), shell);
  aero.enabled = true;
  aero.force = 1e-6;
  aero.r_cp_B = Vec3<double>(0.02, 0.005, -0.01);
  attsim::StateVector<double> x, next;
  x << 0.98, 0.1, -0.15, 0.05, 2e-4, 1.0e-3, -3e-4;
  x.head<4>().normalize();
  attsim::Rk4<attsim::StateVector<double>> rk4;
  const double e0 = attsim::jacobi_integral(d, x, 0.0);
  const int steps = static_cast<int>(3 * 2 * M_PI / d.omega0);
  for (int k = 0; k < steps; ++k) {
    rk4.step(d, x, static_cast<double>(k), 1.0, next);
    x = next;
    x.head<4>().normalize();
  }
  return std::fabs(attsim::jacobi_integral(d, x, steps * 1.0) - e0) / std::fabs(e0);
}
}  // namespace

TEST_GROUP(SignSensitivity){};

TEST(SignSensitivity, TheCorrectModelConservesTheIntegral) {
  const double drift = relative_drift<attsim::ModelSet<double, GG<double>, PD<double>, IM<double>, AD<double>>>();
  CHECK(drift < 1e-10);
}

TEST(SignSensitivity, AFlippedGravityGradientBreaksConservation) {
  const double drift = relative_drift<attsim::ModelSet<double, Flipped<GG<double>>, PD<double>, IM<double>, AD<double>>>();
  CHECK(drift > 1e-6);
}

TEST(SignSensitivity, AFlippedPermanentDipoleBreaksConservation) {
  const double drift = relative_drift<attsim::ModelSet<double, GG<double>, Flipped<PD<double>>, IM<double>, AD<double>>>();
  CHECK(drift > 1e-6);
}

TEST(SignSensitivity, AFlippedShellBreaksConservation) {
  const double drift = relative_drift<attsim::ModelSet<double, GG<double>, PD<double>, Flipped<IM<double>>, AD<double>>>();
  CHECK(drift > 1e-6);
}

TEST(SignSensitivity, AFlippedDragBreaksConservation) {
  const double drift = relative_drift<attsim::ModelSet<double, GG<double>, PD<double>, IM<double>, Flipped<AD<double>>>>();
  CHECK(drift > 1e-6);
}
