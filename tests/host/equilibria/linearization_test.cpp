// linearization_test.cpp — the 6×6 linearisation against (a) a finite-difference Jacobian of the firmware's
// own right-hand side, (b) the closed-form pitch and roll–yaw frequencies of a gravity-gradient satellite,
// (c) gyroscopic stabilisation in the DeBra–Delp region, and (d) Kelvin–Tait–Chetaev: odd Morse index
// means unstable.
#include <algorithm>
#include <cmath>
#include <complex>
#include <vector>

#include <Eigen/Core>

#include "attsim/equilibria/finder.hpp"
#include "attsim/equilibria/linearization.hpp"
#include "attsim/math/quaternion.hpp"
#include "attsim/sim/simulator.hpp"
#include "bodies.hpp"
#include "default_satellite.hpp"

#include "CppUTest/TestHarness.h"

using attsim::equilibria::EquilibriumSet;
using attsim::equilibria::find_equilibria;
using attsim::equilibria::LinearStability;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

namespace {

// d(φ, ω_rel)/dt by central differences of attsim::Simulator<double>::dynamics() about C0 at rest in O.
Matrix6d firmware_jacobian(const attsim::SimulatorParams<double>& p, const Matrix3d& C0) {
  attsim::Simulator<double> sim;
  attsim::SimulatorParams<double> q = p;
  q.q_OB = attsim::quaternion_from_dcm<double>(attsim::Mat3<double>(C0));
  CHECK(sim.init(q) == attsim::Status::ok);
  const double w0 = p.orbit.rate();
  const attsim::Vec4<double> q0 = sim.q_OB();
  auto rhs = [&](const Vector3d& phi, const Vector3d& w_rel) {
    // q = q0 ⊗ exp(φ/2): the body-axis rotation φ; ω = ω_rel + ω0 Ŷ_B.
    const double a = phi.norm();
    attsim::Vec4<double> dq(1, 0, 0, 0);
    if (a > 0) dq << std::cos(a / 2), std::sin(a / 2) * phi(0) / a, std::sin(a / 2) * phi(1) / a, std::sin(a / 2) * phi(2) / a;
    const attsim::Vec4<double> qq = attsim::quaternion_multiply<double>(q0, dq);
    const Matrix3d C = attsim::dcm_from_quaternion<double>(qq);
    const Vector3d Y = C.row(1).transpose();
    attsim::StateVector<double> x, dx;
    x.head<4>() = qq;
    x.tail<3>() = w_rel + w0 * Y;
    sim.dynamics()(x, dx, 0.0);
    Eigen::Matrix<double, 6, 1> out;
    // φ̇ = 2 vec(q⁻¹ q̇) (exact at φ = 0, where it is evaluated to first order); ω̇_rel = ω̇ − ω0 Ŷ × ω_rel.
    const attsim::Vec4<double> r = attsim::quaternion_multiply<double>(attsim::quaternion_conjugate<double>(qq), dx.head<4>());
    out.head<3>() = 2.0 * Vector3d(r(1), r(2), r(3));
    out.tail<3>() = Vector3d(dx.tail<3>()) - w0 * Y.cross(w_rel);
    return out;
  };
  Matrix6d Jac;
  const double hp = 1e-6, hw = 1e-6 * w0;
  for (int k = 0; k < 3; ++k) {
    const Vector3d e = Vector3d::Unit(k);
    Jac.col(k) = (rhs(hp * e, Vector3d::Zero()) - rhs(-hp * e, Vector3d::Zero())) / (2 * hp);
    Jac.col(k + 3) = (rhs(Vector3d::Zero(), hw * e) - rhs(Vector3d::Zero(), -hw * e)) / (2 * hw);
  }
  return Jac;
}

// The imaginary parts of the eigenvalues, sorted ascending.
std::vector<double> frequencies(const std::array<std::complex<double>, 6>& l) {
  std::vector<double> f;
  for (const auto& x : l) f.push_back(x.imag());
  std::sort(f.begin(), f.end());
  return f;
}

}  // namespace

TEST_GROUP(Linearisation){};

TEST(Linearisation, EigenvaluesMatchAFiniteDifferenceJacobianOfTheFirmware) {
  attsim::SimulatorParams<double> p = attsim::host::default_satellite<double>();
  p.inertia = attsim::Vec3<double>(0.031, 0.027, 0.0065);
  p.magnet.m_B = attsim::Vec3<double>(1e-3, -2e-3, 3e-3);
  const EquilibriumSet s = find_equilibria(p);
  CHECK(!s.equilibria.empty());
  for (const auto& e : s.equilibria) {
    const Matrix6d J_fd = firmware_jacobian(p, e.C_OB);
    // The matrix itself (the eigenvalues alone would not see the sign of the gyroscopic block, since the
    // spectrum of a gyroscopic system is symmetric under λ → −λ).
    Vector3d g;
    Matrix3d H;
    s.potential.derivatives(e.C_OB, g, H);
    const Matrix6d A = attsim::equilibria::linearised_matrix(s.potential, e.C_OB, H);
    const double w0 = p.orbit.rate();
    auto block = [](const Matrix6d& M, int r, int c) { return Matrix3d(M.block(r, c, 3, 3)); };
    const double stiffness = block(A, 3, 0).norm();
    CHECK((block(A, 0, 0) - block(J_fd, 0, 0)).norm() <= 1e-6);
    CHECK((block(A, 0, 3) - block(J_fd, 0, 3)).norm() <= 1e-6);
    CHECK((block(A, 3, 0) - block(J_fd, 3, 0)).norm() <= 1e-6 * stiffness);
    CHECK((block(A, 3, 3) - block(J_fd, 3, 3)).norm() <= 1e-6 * w0);
    CHECK(block(A, 3, 3).norm() > 0.1 * w0);
    // (Eigen's eigen-decomposition of the finite-difference matrix; the library's matrix A is not used.)
    const auto fd_sorted = attsim::equilibria::sorted_eigenvalues(J_fd);
    std::vector<std::complex<double>> fd(fd_sorted.begin(), fd_sorted.end());
    // Pair each eigenvalue of the linearisation with the nearest remaining finite-difference one.
    for (const std::complex<double>& l : e.linear.eigenvalues) {
      std::size_t best = 0;
      for (std::size_t i = 1; i < fd.size(); ++i)
        if (std::abs(fd[i] - l) < std::abs(fd[best] - l)) best = i;
      CHECK(std::abs(fd[best] - l) <= 1e-6 * e.linear.spectral_radius);
      fd.erase(fd.begin() + static_cast<std::ptrdiff_t>(best));
    }
  }
}

TEST(Linearisation, GravityGradientMinimumHasTheClosedFormPitchAndRollYawFrequencies) {
  // Orbital axes 1 = X (along track), 2 = Y (normal), 3 = Z (radial) carry moments J1, J2, J3. Pitch:
  // ω_p² = 3 ω0² (J1 − J3)/J2. Roll–yaw: s⁴ + s² ω0² (1 + 3 kR + kR kY) + 4 ω0⁴ kR kY = 0 with
  // kR = (J2 − J3)/J1, kY = (J2 − J1)/J3 (the classical gravity-gradient result).
  const double A = 0.03, B = 0.025, C = 0.006;
  const attsim::SimulatorParams<double> p = attsim::test::gravity_gradient_body(A, B, C);
  const double w0 = p.orbit.rate();
  const EquilibriumSet s = find_equilibria(p);
  int minima = 0;
  for (const auto& e : s.equilibria) {
    if (!e.energy_minimum) continue;
    ++minima;
    CHECK(e.linear.stability == LinearStability::stable);
    const double J1 = B, J2 = A, J3 = C;  // at the minimum: x along Y, z along Z, y along X
    const double wp = w0 * std::sqrt(3.0 * (J1 - J3) / J2);
    const double kR = (J2 - J3) / J1, kY = (J2 - J1) / J3;
    const double b = w0 * w0 * (1 + 3 * kR + kR * kY), c = 4 * std::pow(w0, 4) * kR * kY;
    const double s1 = std::sqrt((b - std::sqrt(b * b - 4 * c)) / 2), s2 = std::sqrt((b + std::sqrt(b * b - 4 * c)) / 2);
    std::vector<double> expected{-wp, wp, -s1, s1, -s2, s2};
    std::sort(expected.begin(), expected.end());
    const std::vector<double> got = frequencies(e.linear.eigenvalues);
    for (std::size_t i = 0; i < 6; ++i) DOUBLES_EQUAL(expected[i] / w0, got[i] / w0, 1e-10);
    for (const auto& l : e.linear.eigenvalues) CHECK(std::fabs(l.real()) <= 1e-12 * w0);
  }
  LONGS_EQUAL(4, minima);
}

TEST(Linearisation, GyroscopicStabilisationInTheDeBraDelpRegion) {
  // J1 = 1 (along track) > J3 = 0.9 (radial) > J2 = 0.85 (normal): kR = −0.05, kY = −1/6; the roll–yaw
  // quartic has 1 + 3kR + kR kY = 0.858 > 4 sqrt(kR kY) = 0.365, so all roots are imaginary although
  // the potential has two negative directions (index 2): stable only through the gyroscopic terms.
  const attsim::SimulatorParams<double> p = attsim::test::gravity_gradient_body(1.0, 0.85, 0.9);
  const EquilibriumSet s = find_equilibria(p);
  bool seen = false;
  for (const auto& e : s.equilibria) {
    if ((e.C_OB - Matrix3d::Identity()).norm() > 1e-9) continue;
    seen = true;
    CHECK_FALSE(e.energy_minimum);
    LONGS_EQUAL(2, e.morse_index);
    CHECK(e.linear.stability == LinearStability::stable);
  }
  CHECK(seen);
}

TEST(Linearisation, OddMorseIndexIsAlwaysUnstableAndAnEnergyMinimumAlwaysStable) {
  // det A = det(J⁻¹ H) < 0 for an odd index forces a positive real eigenvalue (Kelvin–Tait–Chetaev).
  std::vector<attsim::SimulatorParams<double>> cases{attsim::host::default_satellite<double>(), attsim::test::gravity_gradient_body(0.03, 0.025, 0.006),
                                                     attsim::test::gravity_gradient_body(1.0, 0.85, 0.9)};
  cases[1].aero.enabled = true;
  cases[1].aero.force = 1e-6;
  cases[1].aero.r_cp_B = attsim::Vec3<double>(0.01, 0.01, 0.02);
  for (const auto& p : cases) {
    for (const auto& e : find_equilibria(p).equilibria) {
      if (e.morse_index % 2 == 1) CHECK(e.linear.stability == LinearStability::unstable);
      if (e.energy_minimum) CHECK(e.linear.stability == LinearStability::stable);
      if (e.morse_index % 2 == 1) CHECK(e.linear.max_real_part > 0.0);
    }
  }
}
