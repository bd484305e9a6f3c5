// attsim/field/igrf.hpp — the International Geomagnetic Reference Field (IGRF-14) to degree N ≤ 13.
//
// Frames and conventions (docs/field.md):
//   E  Earth-fixed (ITRF-like): E1 to the Greenwich meridian in the equator, E3 to the north pole.
//   Geocentric spherical at a point r_E: r (radius), θ (colatitude from E3), φ (east longitude);
//   B_r outward, B_θ southward, B_φ eastward; north X = −B_θ, east Y = B_φ, down Z = −B_r.
// The potential, with Schmidt semi-normalised P_n^m and the reference radius a = 6371.2 km,
//   V = a Σ_{n=1..N} (a/r)^{n+1} Σ_{m=0..n} (g_nm cos mφ + h_nm sin mφ) P_n^m(cos θ),   B = −∇V.
// The coefficients for one epoch are formed once by init(): linear interpolation between the 5-year
// models 1900…2025, the secular variation from 2025 to 2030; other epochs are refused.
//
// Evaluation (no trigonometric call, no heap, no table built at run time): the Legendre functions are
// carried column by column (fixed m, rising n) in a scaled form whose recursion has one constant,
//   X_n = (a/r) cos θ · X_{n−1} − β_nm (a/r)² X_{n−2},   β_nm = ((n−1)² − m²) / ((2n−1)(2n−3)),
// X_m^m = (a/r)^{m+2} sin^{m−1} θ for m ≥ 1 (P_n^m / sin θ, so the east component is finite at the
// poles) and X_0^0 = (a/r)², with the Schmidt normalisation and 1e-9 [nT → T] folded into the epoch's
// coefficients at init. dX/dθ follows the same recursion. cos mφ, sin mφ come from x/ρ, y/ρ by the
// angle-addition recurrence.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "attsim/core/finite.hpp"
#include "attsim/core/status.hpp"
#include "attsim/core/types.hpp"
#include "attsim/field/igrf14_coefficients.hpp"

namespace attsim {

/// The field in geocentric spherical components at one point [T].
template <typename T> struct SphericalField {
  T r = T(0);      //!< [T] B_r, radial (outward)
  T theta = T(0);  //!< [T] B_θ, along increasing colatitude (southward)
  T phi = T(0);    //!< [T] B_φ, along increasing longitude (eastward)
};

/// Unit vectors of the geocentric spherical frame at a point, in Earth-fixed axes.
template <typename T> struct SphericalAxes {
  T cos_theta = T(1);  //!< [-] cos θ = z / r
  T sin_theta = T(0);  //!< [-] sin θ = ρ / r, ρ = sqrt(x² + y²)
  T cos_phi = T(1);    //!< [-] cos φ = x / ρ (1 on the polar axis)
  T sin_phi = T(0);    //!< [-] sin φ = y / ρ (0 on the polar axis)

  Vec3<T> r_hat() const noexcept { return Vec3<T>(sin_theta * cos_phi, sin_theta * sin_phi, cos_theta); }
  Vec3<T> theta_hat() const noexcept { return Vec3<T>(cos_theta * cos_phi, cos_theta * sin_phi, -sin_theta); }
  Vec3<T> phi_hat() const noexcept { return Vec3<T>(-sin_phi, cos_phi, T(0)); }
};

/// IGRF-14 truncated at degree N (1..13), for one epoch. About 2·K·sizeof(T) bytes of state with
/// K = N + N(N+1)/2 terms (104 at N = 13); the model tables of degrees 1..N are in flash.
template <typename T, int N> class Igrf {
  static_assert(N >= 1 && N <= igrf14::max_degree, "IGRF-14 has degrees 1 to 13");

 public:
  static constexpr int degree = N;                       //!< [-] maximum degree
  static constexpr std::size_t term_count = N + N * (N + 1) / 2;  //!< [-] (n, m) pairs, m = 0..n, n = 1..N
  static constexpr T reference_radius = T(6371200.0);    //!< [m] a, the IGRF reference radius
  static constexpr T first_epoch = T(igrf14::first_year);  //!< [yr] earliest epoch accepted
  static constexpr T last_epoch =
      T(igrf14::last_year + igrf14::secular_variation_years);  //!< [yr] latest epoch accepted

  /// A model with every coefficient zero (B = 0) until init() succeeds.
  Igrf() = default;

  /// True when init() takes `decimal_year` [yr]: first_epoch ≤ decimal_year ≤ last_epoch (NaN is not).
  static constexpr bool epoch_valid(T decimal_year) noexcept {
    return decimal_year >= first_epoch && decimal_year <= last_epoch;
  }

  /// Forms the coefficients for `decimal_year` [yr] (e.g. 2026.5); epoch_out_of_range (and the model
  /// unchanged) unless epoch_valid(decimal_year).
  Status init(T decimal_year) noexcept {
    if (!epoch_valid(decimal_year)) return Status::epoch_out_of_range;
    epoch_ = decimal_year;
    load<1>(decimal_year);
    return Status::ok;
  }

  /// Replaces the epoch's coefficient (n, m) by g_nm = g, h_nm = h [nT] (h ignored for m = 0): a
  /// custom or truncated model, e.g. the axial dipole of g10 alone. True when stored; false, and the
  /// model unchanged, unless 1 ≤ n ≤ N, 0 ≤ m ≤ n and both values are finite.
  [[nodiscard]] bool set_coefficient(int n, int m, T g_nT, T h_nT) noexcept {
    if (n < 1 || n > N || m < 0 || m > n || !is_finite(g_nT) || !is_finite(h_nT)) return false;
    const T f = schmidt_scale(n, m) * T(1e-9);
    Term& term = terms_[static_cast<std::size_t>(index(n, m))];
    term.g = f * g_nT;
    term.h = m == 0 ? T(0) : f * h_nT;
    return true;
  }

  /// The epoch's g_nm [nT] (0 outside 1 ≤ n ≤ N, 0 ≤ m ≤ n).
  T g_nT(int n, int m) const noexcept {
    if (n < 1 || n > N || m < 0 || m > n) return T(0);
    return terms_[static_cast<std::size_t>(index(n, m))].g / (schmidt_scale(n, m) * T(1e-9));
  }

  /// The epoch of the coefficients [yr] (0 before init).
  T epoch() const noexcept { return epoch_; }

  /// The spherical axes at the Earth-fixed position r_E [m] (r_E ≠ 0).
  static SphericalAxes<T> axes(const Vec3<T>& r_E) noexcept {
    SphericalAxes<T> e;
    const T rho2 = r_E(0) * r_E(0) + r_E(1) * r_E(1);
    const T rho = std::sqrt(rho2);
    const T inv_r = T(1) / std::sqrt(rho2 + r_E(2) * r_E(2));
    e.cos_theta = r_E(2) * inv_r;
    e.sin_theta = rho * inv_r;
    if (rho > T(0)) {
      const T inv_rho = T(1) / rho;
      e.cos_phi = r_E(0) * inv_rho;
      e.sin_phi = r_E(1) * inv_rho;
    }
    return e;
  }

  /// B [T] in geocentric spherical components at the Earth-fixed position r_E [m] (r_E ≠ 0).
  SphericalField<T> spherical(const Vec3<T>& r_E) const noexcept {
    return evaluate(axes(r_E), reference_radius / r_E.norm());
  }

  /// B_E [T], Earth-fixed Cartesian, at the Earth-fixed position r_E [m] (r_E ≠ 0).
  Vec3<T> earth_fixed(const Vec3<T>& r_E) const noexcept {
    const SphericalAxes<T> e = axes(r_E);
    const SphericalField<T> b = evaluate(e, reference_radius / r_E.norm());
    return b.r * e.r_hat() + b.theta * e.theta_hat() + b.phi * e.phi_hat();
  }

  /// B [T] at the point of spherical axes e and a/r = u (the core of spherical() and earth_fixed()).
  SphericalField<T> evaluate(const SphericalAxes<T>& e, T u) const noexcept {
    const T c = e.cos_theta, s = e.sin_theta;
    const T cu = c * u, su = s * u, q = u * u;
    const Term* t = terms_.data();
    const T* beta = kBeta.data();

    // Column m = 0 (h_n0 = 0, no east part): X carries (a/r)^{n+2} P_n^0 / f_n0. Two terms per pass,
    // the pair (x1, x2) updated in place (no register moves between terms).
    T b_r = T(0), b_t = T(0), b_p = T(0);
    {
      T x1 = q, x2 = T(0), d1 = T(0), d2 = T(0), np1 = T(2);  // n = 0: X = (a/r)², dX/dθ = 0
      int n = 1;
      auto term = [&](T& x_new, T& d_new, T x_prev, T d_prev) {
        const T bq = *beta++ * q;
        x_new = cu * x_prev - bq * x_new;
        d_new = cu * d_prev - su * x_prev - bq * d_new;
        b_r += np1 * (t->g * x_new);
        b_t += t->g * d_new;
        ++t, np1 += T(1);
      };
      for (; n + 1 <= N; n += 2) {
        term(x2, d2, x1, d1);
        term(x1, d1, x2, d2);
      }
      if (n <= N) term(x2, d2, x1, d1);
    }
    // Columns m ≥ 1: X carries (a/r)^{n+2} P_n^m / (f_nm sin θ).
    const T w = su * s;  // (a/r) sin² θ: the sin θ · P term of dP/dθ, in units of X
    T cm = T(1), sm = T(0), diag = q * u, mc = T(0);
    for (int m = 1; m <= N; ++m) {
      const T cm_next = cm * e.cos_phi - sm * e.sin_phi;
      sm = sm * e.cos_phi + cm * e.sin_phi;
      cm = cm_next;
      if (m > 1) diag *= su;
      mc += c;
      T x1 = diag, x2 = T(0), d1 = mc * diag, d2 = T(0), np1 = T(m + 1);
      T rg = t->g * x1, rh = t->h * x1;  // Σ (n+1) g X, Σ (n+1) h X (the n = m term first)
      T pg = rg, ph = rh;                 // Σ g X, Σ h X
      T tg = t->g * d1, th = t->h * d1;   // Σ g dX, Σ h dX
      rg *= np1, rh *= np1;
      ++t, ++beta;
      auto term = [&](T& x_new, T& d_new, T x_prev, T d_prev) {
        np1 += T(1);
        const T bq = *beta++ * q;
        x_new = cu * x_prev - bq * x_new;
        d_new = cu * d_prev - w * x_prev - bq * d_new;
        const T gx = t->g * x_new, hx = t->h * x_new;
        pg += gx, ph += hx;
        rg += np1 * gx, rh += np1 * hx;
        tg += t->g * d_new, th += t->h * d_new;
        ++t;
      };
      int n = m + 1;
      for (; n + 1 <= N; n += 2) {
        term(x2, d2, x1, d1);
        term(x1, d1, x2, d2);
      }
      if (n <= N) term(x2, d2, x1, d1);
      b_r += s * (cm * rg + sm * rh);
      b_t += cm * tg + sm * th;
      b_p += T(m) * (cm * ph - sm * pg);
    }
    SphericalField<T> b;
    b.r = b_r;
    b.theta = -b_t;
    b.phi = -b_p;
    return b;
  }

  /// Index of (n, m) in the evaluation order: columns m = 0..N, each with n = max(m, 1)..N.
  static constexpr int index(int n, int m) noexcept {
    if (m == 0) return n - 1;
    int k = N;
    for (int j = 1; j < m; ++j) k += N - j + 1;
    return k + (n - m);
  }

 private:
  /// One (n, m) pair of the epoch: g_nm, h_nm [T] times the scale of the recursion's functions.
  struct Term {
    T g = T(0);  //!< [T] f_nm g_nm
    T h = T(0);  //!< [T] f_nm h_nm
  };

  static constexpr std::array<T, term_count> make_beta() noexcept {
    std::array<T, term_count> b{};
    for (int m = 0; m <= N; ++m) {
      for (int n = (m == 0 ? 1 : m); n <= N; ++n) {
        const int num = (n - 1) * (n - 1) - m * m;
        b[static_cast<unsigned>(index(n, m))] = num <= 0 ? T(0) : T(num) / T((2 * n - 1) * (2 * n - 3));
      }
    }
    return b;
  }
  static constexpr std::array<T, term_count> kBeta = make_beta();  //!< [-] β_nm in evaluation order

  /// Fills the terms of degree n and the degrees above it (up to N) for the epoch t [yr].
  template <int n> void load(T t) noexcept {
    if constexpr (n <= N) {
      load_degree(n, &igrf14::Degree<n>::centi_nT[0][0], t);
      load<n + 1>(t);
    }
  }

  /// The terms of degree n from its table (2n+1 rows of model_count+1 values, 0.01 nT) at epoch t [yr].
  void load_degree(int n, const std::int32_t* rows, T t) noexcept {
    constexpr int last = igrf14::model_count - 1, stride = igrf14::model_count + 1;
    const T since_first = t - first_epoch;
    int k = static_cast<int>(since_first / T(igrf14::model_step_years));
    if (k > last) k = last;
    const T years = since_first - T(k * igrf14::model_step_years);  // [yr] since model k
    // Interpolation weight per 0.01 nT of the difference to the next model (or of the yearly rate).
    const T per_centi = (k == last ? years : years / T(igrf14::model_step_years)) / T(100);
    auto coefficient = [&](int row) {
      const std::int32_t* v = rows + static_cast<std::ptrdiff_t>(row) * stride;
      const std::int32_t step = k == last ? v[last + 1] : v[k + 1] - v[k];  // exact in 32 bits
      return T(v[k]) / T(100) + T(step) * per_centi;
    };
    for (int m = 0; m <= n; ++m) {
      const T f = schmidt_scale(n, m) * T(1e-9);
      Term& term = terms_[static_cast<std::size_t>(index(n, m))];
      term.g = f * coefficient(m == 0 ? 0 : 2 * m - 1);
      term.h = m == 0 ? T(0) : f * coefficient(2 * m);
    }
  }

  /// f_nm: Schmidt P_n^m = f_nm · (the recursion's function without (a/r) and the sin θ division).
  /// f_mm = Π_{j=2..m} sqrt((2j−1)/(2j)), f_nm = f_{n−1,m} (2n−1) / sqrt(n² − m²).
  static T schmidt_scale(int n, int m) noexcept {
    T f = T(1);
    for (int j = 2; j <= m; ++j) f *= std::sqrt(T(2 * j - 1) / T(2 * j));
    for (int k = m + 1; k <= n; ++k) f *= T(2 * k - 1) / std::sqrt(T(k * k - m * m));
    return f;
  }

  std::array<Term, term_count> terms_{};  //!< the epoch's scaled coefficients, evaluation order
  T epoch_ = T(0);                        //!< [yr] decimal year of the coefficients
};

}  // namespace attsim
