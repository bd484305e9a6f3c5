// reference_igrf.hpp — the reference's own IGRF-14 field on the circular orbit, in Real (long double).
//
// Written for the reference from the definitions, by another route than the firmware's
// (field/igrf.hpp, field/igrf_field.hpp), sharing only the data (the generated table of the file's
// coefficients, 0.01 nT) and the conventions of docs/field.md:
//   coefficients: linear interpolation between the 5-year models (the secular variation after the last),
//     done here per coefficient;
//   Schmidt functions: P_n^m(θ) = S_nm sin^m θ Q_nm(cos θ), with Q_nm = d^m P_n/dx^m expanded once into
//     its explicit polynomial (Rodrigues' sum, no recursion), dP_n^m/dθ = S_nm (m sin^(m−1) θ cos θ Q
//     − sin^(m+1) θ Q');
//   cos mφ, sin mφ from std::cos, std::sin of m φ, φ = atan2(y, x);
//   position: r_I = R (cos Ω cos u − sin Ω sin u cos i, sin Ω cos u + cos Ω sin u cos i, sin u sin i) in
//     the inertial frame (I1 at the ERA's origin), r_E = R3(θ) r_I with θ = θ0 + ω_E t;
//   orbital axes from the inertial state: Ẑ = r̂, Ŷ = (r × v)/|r × v|, X̂ = Ŷ × Ẑ;
//   the field's rate in O by a fourth-order central difference of B_O(t) (step 1/8 s: truncation
//     ≈ (13 ω0)^4 h^4 / 30 ≈ 1e-10 of the rate, rounding ≈ 1e-18 / h).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "attsim/field/igrf14_coefficients.hpp"

namespace attsim::host::reference {

template <typename Real> class ReferenceIgrf {
 public:
  static constexpr int kMaxDegree = 13;        //!< IGRF-14's highest degree
  static constexpr Real kA = Real(6371200.0L);  //!< [m] IGRF reference radius

  ReferenceIgrf() = default;

  /// The field of degrees 1..degree at the decimal year `year` on the circular orbit of radius R [m],
  /// inclination i [rad], RAAN Ω [rad]; θ0 [rad] the Earth rotation angle at t = 0.
  ReferenceIgrf(int degree, Real year, Real R, Real inclination, Real raan, Real theta0)
      : degree_(degree), R_(R), inc_(inclination), raan_(raan), theta0_(theta0) {
    load<1>(year);
    for (int n = 1; n <= degree_; ++n)
      for (int m = 0; m <= n; ++m) expand(n, m);
  }

  /// B_O [T] at argument of latitude u [rad] and time t [s].
  std::array<Real, 3> orbital(Real u, Real t) const {
    const Real cO = std::cos(raan_), sO = std::sin(raan_), ci = std::cos(inc_), si = std::sin(inc_);
    const Real cu = std::cos(u), su = std::sin(u);
    const std::array<Real, 3> r{R_ * (cO * cu - sO * su * ci), R_ * (sO * cu + cO * su * ci), R_ * su * si};
    const std::array<Real, 3> v{-cO * su - sO * cu * ci, -sO * su + cO * cu * ci, cu * si};  // direction
    const Real th = theta0_ + kEarthRate * t, ct = std::cos(th), st = std::sin(th);
    const std::array<Real, 3> r_E{ct * r[0] + st * r[1], -st * r[0] + ct * r[1], r[2]};
    const std::array<Real, 3> B_E = earth_fixed(r_E);
    const std::array<Real, 3> B_I{ct * B_E[0] - st * B_E[1], st * B_E[0] + ct * B_E[1], B_E[2]};
    const std::array<Real, 3> Z = unit(r), Y = unit(cross(r, v)), X = cross(Y, Z);
    return {dot(X, B_I), dot(Y, B_I), dot(Z, B_I)};
  }

  /// dB_O/dt [T/s] at time t on the orbit u(t) = u0 + ω0 t.
  std::array<Real, 3> orbital_rate(Real u0, Real omega0, Real t) const {
    const Real h = Real(0.125);
    const auto B = [&](Real s) { return orbital(u0 + omega0 * s, s); };
    const auto p1 = B(t + h), m1 = B(t - h), p2 = B(t + 2 * h), m2 = B(t - 2 * h);
    std::array<Real, 3> d{};
    for (std::size_t i = 0; i < 3; ++i) d[i] = (Real(8) * (p1[i] - m1[i]) - (p2[i] - m2[i])) / (Real(12) * h);
    return d;
  }

  /// B_E [T], Earth-fixed, at the Earth-fixed position r_E [m].
  std::array<Real, 3> earth_fixed(const std::array<Real, 3>& p) const {
    const Real rho = std::sqrt(p[0] * p[0] + p[1] * p[1]);
    const Real r = std::sqrt(rho * rho + p[2] * p[2]);
    const Real c = p[2] / r, s = rho / r, phi = std::atan2(p[1], p[0]);
    Real Br = 0, Bt = 0, Bp = 0;
    Real cos_m[kMaxDegree + 1], sin_m[kMaxDegree + 1];
    for (int m = 0; m <= degree_; ++m) cos_m[m] = std::cos(Real(m) * phi), sin_m[m] = std::sin(Real(m) * phi);
    for (int n = 1; n <= degree_; ++n) {
      const Real k = pow_int(kA / r, n + 2);
      for (int m = 0; m <= n; ++m) {
        const Real cm = cos_m[m], sm = sin_m[m];
        const Real gh = g_[n][m] * cm + h_[n][m] * sm;
        const Real q = poly(n, m, c), dq = dpoly(n, m, c), S = S_[n][m];
        const Real P = S * pow_int(s, m) * q;
        const Real dP = S * ((m > 0 ? Real(m) * pow_int(s, m - 1) * c * q : Real(0)) - pow_int(s, m + 1) * dq);
        Br += Real(n + 1) * k * gh * P;
        Bt -= k * gh * dP;
        if (m > 0) Bp += k * Real(m) * (g_[n][m] * sm - h_[n][m] * cm) * S * pow_int(s, m - 1) * q;  // P / sin θ
      }
    }
    const Real cp = rho > 0 ? p[0] / rho : Real(1), sp = rho > 0 ? p[1] / rho : Real(0);
    // r̂ = (s cp, s sp, c), θ̂ = (c cp, c sp, −s), φ̂ = (−sp, cp, 0); nT → T.
    const Real nT = Real(1e-9L);
    return {nT * (Br * s * cp + Bt * c * cp - Bp * sp), nT * (Br * s * sp + Bt * c * sp + Bp * cp), nT * (Br * c - Bt * s)};
  }

  static constexpr Real kEarthRate = Real(7.2921151467069799e-5L);  //!< [rad/s] 2π·1.00273781191135448/86400

 private:
  template <int n> void load(Real year) {
    if constexpr (n <= kMaxDegree) {
      if (n <= degree_) {
        const auto& rows = igrf14::Degree<n>::centi_nT;
        for (int m = 0; m <= n; ++m) {
          g_[n][m] = interpolate(rows[m == 0 ? 0 : 2 * m - 1], year);
          h_[n][m] = m == 0 ? Real(0) : interpolate(rows[2 * m], year);
        }
      }
      load<n + 1>(year);
    }
  }

  /// [nT] one coefficient at `year` from its row of 0.01 nT values.
  static Real interpolate(const std::int32_t (&row)[igrf14::model_count + 1], Real year) {
    const Real last = Real(igrf14::last_year);
    if (year >= last) return (Real(row[igrf14::model_count - 1]) + Real(row[igrf14::model_count]) * (year - last)) / 100;
    const Real x = (year - Real(igrf14::first_year)) / Real(igrf14::model_step_years);
    const int i = static_cast<int>(std::floor(x));
    return (Real(row[i]) + (x - Real(i)) * Real(row[i + 1] - row[i])) / 100;
  }

  /// Q_nm(x) = d^m P_n / dx^m = 2^-n Σ_k (−1)^k C(n,k) C(2n−2k,n) (n−2k)!/(n−2k−m)! x^(n−2k−m); S_nm.
  void expand(int n, int m) {
    for (int k = 0; 2 * k <= n - m; ++k) {
      const int p = n - 2 * k;
      const Real term = binom(n, k) * binom(2 * n - 2 * k, n) * fact(p) / fact(p - m) / pow_int(Real(2), n);
      coef_[n][m][p - m] = (k % 2 == 0) ? term : -term;
    }
    S_[n][m] = std::sqrt((m == 0 ? Real(1) : Real(2)) * fact(n - m) / fact(n + m));
  }

  Real poly(int n, int m, Real x) const {
    Real sum = 0;
    for (int j = n - m; j >= 0; --j) sum = sum * x + coef_[n][m][j];
    return sum;
  }
  Real dpoly(int n, int m, Real x) const {
    Real sum = 0;
    for (int j = n - m; j >= 1; --j) sum = sum * x + Real(j) * coef_[n][m][j];
    return sum;
  }

  static Real fact(int n) {
    Real f = 1;
    for (int i = 2; i <= n; ++i) f *= Real(i);
    return f;
  }
  static Real binom(int a, int b) { return fact(a) / (fact(b) * fact(a - b)); }
  static Real pow_int(Real x, int k) {
    Real p = 1;
    for (int i = 0; i < k; ++i) p *= x;
    return p;
  }
  static std::array<Real, 3> cross(const std::array<Real, 3>& a, const std::array<Real, 3>& b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  }
  static Real dot(const std::array<Real, 3>& a, const std::array<Real, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  static std::array<Real, 3> unit(const std::array<Real, 3>& a) {
    const Real n = std::sqrt(dot(a, a));
    return {a[0] / n, a[1] / n, a[2] / n};
  }

  int degree_ = 0;
  Real R_ = 0, inc_ = 0, raan_ = 0, theta0_ = 0;  //!< [m], [rad], [rad], [rad]
  Real g_[kMaxDegree + 1][kMaxDegree + 1] = {};   //!< [nT] g_nm at the epoch
  Real h_[kMaxDegree + 1][kMaxDegree + 1] = {};   //!< [nT] h_nm at the epoch
  Real S_[kMaxDegree + 1][kMaxDegree + 1] = {};   //!< [-] Schmidt factor sqrt((2 − δ_m0)(n−m)!/(n+m)!)
  Real coef_[kMaxDegree + 1][kMaxDegree + 1][kMaxDegree + 1] = {};  //!< Q_nm's coefficient of x^j
};

}  // namespace attsim::host::reference
