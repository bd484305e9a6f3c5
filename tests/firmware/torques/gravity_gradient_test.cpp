// gravity_gradient_test.cpp — M_gg = 3ω0² Ẑ_B × (J Ẑ_B) (docs/model.md §4.1) against Newton's attraction
// summed over a body made of point masses, and its potential against their gravitational energy.
//
// The body: three pairs of equal point masses at ±l along each body axis, centre of mass at the origin.
// With s_i = 2 m_i l² (m_i the mass of each point of pair i), its principal moments are A = s_y + s_z,
// B = s_x + s_z, C = s_x + s_y. A point Earth of parameter μ at distance R along −Z pulls the mass at r_i
// (body axes) with −μ m_i ρ_i / |ρ_i|³, ρ_i = R Ẑ_B + r_i; the torque about the centre of mass is
// Σ r_i × F_i and the energy −Σ μ m_i / |ρ_i|. The quadrupole formula with ω0² = μ/R³ is the leading term
// in l/R of both; the body is symmetric under r → −r, so the next term is smaller by (l/R)², 1e-8 here.
// Sums in long double: the torque loses l/R of its relative precision to cancellation, the energy (l/R)².
#include <cmath>

#include "attsim/torques/gravity_gradient.hpp"
#include "support/torque_fixture.hpp"

#include "CppUTest/TestHarness.h"

using attsim::Mat3;
using attsim::Vec3;

namespace {

using L = long double;

constexpr L kArm = 0.1L;       //!< [m] l, distance of each point mass from the centre of mass
constexpr L kRadius = 1.0e3L;  //!< [m] R, so l/R = 1e-4
constexpr L kOmega0 = static_cast<L>(attsim::test::kOmega0);  //!< [rad/s]
constexpr L kMu = kOmega0 * kOmega0 * kRadius * kRadius * kRadius;  //!< [m³/s²] μ = ω0² R³

struct PointMassBody {
  L mass[3];  //!< [kg] each of the two points on body axis i

  explicit PointMassBody(const Vec3<double>& s) {
    for (int i = 0; i < 3; ++i) mass[i] = static_cast<L>(s(i)) / (2.0L * kArm * kArm);
  }
  Vec3<double> inertia() const {
    const double s0 = static_cast<double>(2.0L * mass[0] * kArm * kArm), s1 = static_cast<double>(2.0L * mass[1] * kArm * kArm),
                 s2 = static_cast<double>(2.0L * mass[2] * kArm * kArm);
    return Vec3<double>(s1 + s2, s0 + s2, s0 + s1);
  }
  // Calls f(m, r) for each of the six points, r in body axes [m].
  template <typename F> void each_point(F f) const {
    for (int i = 0; i < 3; ++i)
      for (L sign : {1.0L, -1.0L}) {
        L r[3] = {0, 0, 0};
        r[i] = sign * kArm;
        f(mass[i], r);
      }
  }
  // Torque about the centre of mass [N m], body axes, with the Earth's centre at −R Ẑ_B.
  Vec3<double> newton_torque(const Vec3<double>& Z_B) const {
    L M[3] = {0, 0, 0};
    each_point([&](L m, const L* r) {
      const L rho[3] = {kRadius * static_cast<L>(Z_B(0)) + r[0], kRadius * static_cast<L>(Z_B(1)) + r[1],
                        kRadius * static_cast<L>(Z_B(2)) + r[2]};
      const L d = std::sqrt(rho[0] * rho[0] + rho[1] * rho[1] + rho[2] * rho[2]);
      const L k = -kMu * m / (d * d * d);
      const L F[3] = {k * rho[0], k * rho[1], k * rho[2]};
      M[0] += r[1] * F[2] - r[2] * F[1];
      M[1] += r[2] * F[0] - r[0] * F[2];
      M[2] += r[0] * F[1] - r[1] * F[0];
    });
    return Vec3<double>(static_cast<double>(M[0]), static_cast<double>(M[1]), static_cast<double>(M[2]));
  }
  // Gravitational energy [J] with the Earth's centre at −R Ẑ_B.
  L newton_energy(const Vec3<double>& Z_B) const {
    L U = 0;
    each_point([&](L m, const L* r) {
      const L rho[3] = {kRadius * static_cast<L>(Z_B(0)) + r[0], kRadius * static_cast<L>(Z_B(1)) + r[1],
                        kRadius * static_cast<L>(Z_B(2)) + r[2]};
      U -= kMu * m / std::sqrt(rho[0] * rho[0] + rho[1] * rho[1] + rho[2] * rho[2]);
    });
    return U;
  }
};

// Truncation (l/R)² = 1e-8 times the hexadecapole's coefficient; float adds its own rounding.
template <typename T> constexpr double point_mass_tolerance() { return sizeof(T) == sizeof(double) ? 1e-7 : 1e-5; }

template <typename T> void check_against_point_masses(std::uint64_t seed) {
  attsim::test::Random rng(seed);
  attsim::GravityGradient<T> gg;
  for (int n = 0; n < attsim::test::kSamples; ++n) {
    const PointMassBody body(Vec3<double>(rng.uniform(0.0, 0.02), rng.uniform(0.0, 0.02), rng.uniform(0.0, 0.02)));
    const Vec3<double> J = body.inertia();
    const auto c = attsim::test::make_context<T>(rng.unit_quaternion(), J, attsim::test::kOmega0, Vec3<double>::Zero());
    // The Earth along −Ẑ_B at exactly R: a float Ẑ_B is unit only to ε, which would move the energy
    // −μM/R by 1e-7 of itself, ten times the orientation-dependent part tested here.
    const Vec3<double> Z_B = attsim::test::direction_cosines(c).row(2).transpose().normalized();
    const double w02 = std::pow(static_cast<double>(c.omega0), 2), scale = 3.0 * w02 * J.maxCoeff();
    DOUBLES_EQUAL(0.0, (gg.torque(c).template cast<double>() - body.newton_torque(Z_B)).norm() / scale,
                  point_mass_tolerance<T>());
    // The energy against its value with the body's z axis radial (the potential there: (3/2) ω0² C).
    const Vec3<double> z(0, 0, 1);
    const double dU = static_cast<double>(body.newton_energy(Z_B) - body.newton_energy(z));
    const double dV = static_cast<double>(gg.potential(c)) - 1.5 * w02 * static_cast<double>(c.inertia(2));
    DOUBLES_EQUAL(0.0, (dV - dU) / scale, point_mass_tolerance<T>());
  }
}

}  // namespace

TEST_GROUP(GravityGradient){};

TEST(GravityGradient, DoubleIsNewtonsAttractionOnSixPointMasses) { check_against_point_masses<double>(21); }

TEST(GravityGradient, FloatIsNewtonsAttractionOnSixPointMasses) { check_against_point_masses<float>(22); }

TEST(GravityGradient, VanishesWhenAPrincipalAxisIsRadial) {
  const auto c = attsim::test::make_context<double>(attsim::Vec4<double>(1, 0, 0, 0), Vec3<double>(0.03, 0.02, 0.01),
                                                    1e-3, Vec3<double>::Zero());
  DOUBLES_EQUAL(0.0, attsim::GravityGradient<double>{}.torque(c).norm(), 0.0);
}

TEST(GravityGradient, RestoresAPitchedBodyWhoseLongAxisIsNearRadial) {
  // Long (minimum-inertia) axis z near the radius vector, pitched by +0.1 rad: the restoring torque
  // about y opposes the pitch; a body with B > A is pushed back toward Z, never away from it.
  const double th = 0.1;
  const attsim::Vec4<double> q(std::cos(th / 2), 0, std::sin(th / 2), 0);
  const auto c = attsim::test::make_context<double>(q, Vec3<double>(0.03, 0.03, 0.006), 1e-3, Vec3<double>::Zero());
  CHECK(attsim::GravityGradient<double>{}.torque(c)(1) < 0.0);
}
