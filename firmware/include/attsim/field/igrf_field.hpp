// attsim/field/igrf_field.hpp — IGRF-14 of degree N as the dynamics' field policy (docs/field.md).
//
// Frames (docs/model.md §1, §3; docs/field.md): N is the node frame (N1 to the ascending node, N3 north),
// E the Earth-fixed frame (E1 to Greenwich, E3 north). Both share the pole; E1 lies at the angle
// λ(t) = θ(t) − Ω east of N1, with θ the Earth rotation angle (field/earth_rotation.hpp) and Ω the RAAN,
// so v_E = R3(λ) v_N with R3(λ) = [[cos λ, sin λ, 0], [−sin λ, cos λ, 0], [0, 0, 1]].
// On the circular orbit (i, u = u0 + ω0 t) the orbital axes in N are (model.md §1, §3)
//   Ẑ_N = (cos u, cos i sin u, sin i sin u)     radius, outward
//   X̂_N = (−sin u, cos i cos u, sin i cos u)    velocity
//   Ŷ_N = (0, −sin i, cos i)                    orbit normal r × v
// (the axes for which the aligned dipole B_N = B0 (N̂3 − 3 (N̂3·Ẑ) Ẑ) gives docs/model.md §4's
// B_O = B0 (sin i cos u, cos i, −2 sin i sin u)). Per evaluation: r̂_E = R3(λ) Ẑ_N, B_E = Igrf(R r̂_E),
// B_N = R3(λ)ᵀ B_E, B_O = (X̂_N·B_N, Ŷ_N·B_N, Ẑ_N·B_N).
//
// The rate dB_O/dt (for the models that need it) is a central difference in time of B_O itself,
//   (B_O(t + h) − B_O(t − h)) / 2h,  h = rate_step [s],
// the angles at t ± h formed from those at t by the angle-addition formulas with cos, sin of ω0 h and
// ω_E h taken once at set-up (no rounding of u ± ω0 h). Its error is (h²/6)·|d³B_O/dt³| plus rounding
// ≈ ε |B| / h: the field's harmonics of degree n turn at about n·ω0 along the orbit, so with h = 1/256 s
// (double) both are about 1e-10 of ω0 |B| (measured against the reference's fourth-order difference in
// long double: at most 1.2e-10 over 200 random orbits and epochs), and with h = 4 s (float) about 1e-4.
//
// The policy keeps its last result with the (u, t) it was formed at: RK4's stages 2 and 3 share their
// time, and a step's last stage is usually the next step's first, so those calls cost no evaluation; the
// value returned is the same, bit for bit, as a fresh one. The memo makes a const call write to the
// policy: a Simulator in this field, its const read-outs included, is used by one thread at a time.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include "attsim/core/assert.hpp"
#include "attsim/core/finite.hpp"
#include "attsim/core/status.hpp"
#include "attsim/core/types.hpp"
#include "attsim/field/earth_rotation.hpp"
#include "attsim/field/igrf.hpp"
#include "attsim/math/angle_reduction.hpp"
#include "attsim/orbit/circular_orbit.hpp"

namespace attsim {

/// What IGRF needs beyond the circular orbit: where the orbit lies in space and when t = 0 is.
template <typename T> struct IgrfFieldParams {
  T raan = T(0);          //!< [rad] Ω, right ascension of the ascending node (constant: no J2 drift)
  T epoch = T(2025);      //!< [yr] decimal year (UTC) at t = 0; the coefficients are formed for it
  T era_at_epoch = T(0);  //!< [rad] Earth rotation angle θ at t = 0 (earth_rotation_angle, UT1 ≈ UTC)
  int max_degree = 0;     //!< [-] degrees above it are zeroed at set-up (0: all the policy's N; cost stays N's)

  /// non_finite_parameter, or epoch_out_of_range outside IGRF-14's 1900.0 … 2030.0.
  Status validate() const noexcept {
    if (!is_finite(raan) || !is_finite(epoch) || !is_finite(era_at_epoch)) return Status::non_finite_parameter;
    if (!Igrf<T, igrf14::max_degree>::epoch_valid(epoch)) return Status::epoch_out_of_range;
    return Status::ok;
  }
};

/// IGRF-14 to degree N on one circular orbit, as AttitudeDynamics' field (same calls as DipoleField).
template <typename T, int N = 13> class IgrfField {
 public:
  using Params = IgrfFieldParams<T>;  //!< the policy's parameters (an extra of Simulator::init)
  static constexpr int degree = N;    //!< [-] maximum degree
  static constexpr bool rate_normal_is_zero = false;  //!< dB_O/dt has all three components
  /// [s] h of the rate's central difference (see the file comment).
  static constexpr T rate_step = std::is_same_v<T, float> ? T(4) : T(0.00390625);

  IgrfField() = default;

  /// Sets the orbit and the epoch; p must have validated (the coefficients are formed here, once).
  void set(const Params& p, const CircularOrbit<T>& orbit) noexcept {
    [[maybe_unused]] const Status formed = model_.init(p.epoch);
    ATTSIM_ASSERT(formed == Status::ok);  // p validated: the epoch is in range
    for (int n = p.max_degree > 0 ? p.max_degree + 1 : N + 1; n <= N; ++n) {
      for (int m = 0; m <= n; ++m) {
        [[maybe_unused]] const bool zeroed = model_.set_coefficient(n, m, T(0), T(0));
        ATTSIM_ASSERT(zeroed);
      }
    }
    radius_ = orbit.radius;
    a_over_r_ = Igrf<T, N>::reference_radius / orbit.radius;
    sin_i_ = std::sin(orbit.inclination);
    cos_i_ = std::cos(orbit.inclination);
    lambda0_ = p.era_at_epoch - p.raan;
    const T du = orbit.rate() * rate_step, dl = earth_rotation_rate<T> * rate_step;
    cos_du_ = std::cos(du), sin_du_ = std::sin(du);
    cos_dl_ = std::cos(dl), sin_dl_ = std::sin(dl);
    memo_ = Memo{};
  }

  /// B_O [T] at argument of latitude u [rad] and time t [s].
  Vec3<T> orbital(T u, T t) const noexcept {
    if (u == memo_.u && t == memo_.t) return memo_.B_O;
    const T v = reduce_angle(u), l = earth_angle(t);
    memo_ = Memo{u, t, at(std::cos(v), std::sin(v), std::cos(l), std::sin(l)), Vec3<T>::Zero(), false};
    return memo_.B_O;
  }

  /// B_O [T] and dB_O/dt [T/s] at u [rad] and t [s] (ω0 [rad/s] was taken at set-up; the argument is the
  /// dipole's signature).
  void orbital_and_rate(T u, T t, T /*omega0*/, Vec3<T>& B_O, Vec3<T>& dB_O_dt) const noexcept {
    if (u == memo_.u && t == memo_.t && memo_.has_rate) {
      B_O = memo_.B_O;
      dB_O_dt = memo_.dB_O_dt;
      return;
    }
    const T v = reduce_angle(u), l = earth_angle(t);
    const T cu = std::cos(v), su = std::sin(v), cl = std::cos(l), sl = std::sin(l);
    B_O = at(cu, su, cl, sl);
    const Vec3<T> ahead = at(cu * cos_du_ - su * sin_du_, su * cos_du_ + cu * sin_du_,
                             cl * cos_dl_ - sl * sin_dl_, sl * cos_dl_ + cl * sin_dl_);
    const Vec3<T> behind = at(cu * cos_du_ + su * sin_du_, su * cos_du_ - cu * sin_du_,
                              cl * cos_dl_ + sl * sin_dl_, sl * cos_dl_ - cl * sin_dl_);
    dB_O_dt = (ahead - behind) * (T(0.5) / rate_step);
    memo_ = Memo{u, t, B_O, dB_O_dt, true};
  }

  /// λ = θ − Ω [rad] at t [s], reduced to [−π, π].
  T earth_angle(T t) const noexcept { return reduce_angle(lambda0_ + earth_rotation_rate<T> * t); }

  /// Satellite position r_E [m], Earth-fixed, at u [rad] and t [s] (what the field is evaluated at).
  Vec3<T> position_earth_fixed(T u, T t) const noexcept {
    const T v = reduce_angle(u), l = earth_angle(t);
    return radius_ * to_earth(std::cos(v), std::sin(v), std::cos(l), std::sin(l));
  }

  /// The field never stays constant in O (the Jacobi integral is undefined with a magnetic model on).
  static constexpr bool constant_in_orbit_frame() noexcept { return false; }

  /// The spherical-harmonic model (e.g. to replace coefficients after set-up: set_coefficient).
  Igrf<T, N>& model() noexcept {
    memo_ = Memo{};  // the caller may change the coefficients
    return model_;
  }
  const Igrf<T, N>& model() const noexcept { return model_; }

 private:
  /// r̂_E = R3(λ) Ẑ_N for cos, sin of u and λ.
  Vec3<T> to_earth(T cu, T su, T cl, T sl) const noexcept {
    const T z1 = cos_i_ * su;
    return Vec3<T>(cl * cu + sl * z1, cl * z1 - sl * cu, sin_i_ * su);
  }

  /// B_O [T] for cos, sin of u and λ (the file comment's chain).
  Vec3<T> at(T cu, T su, T cl, T sl) const noexcept {
    const Vec3<T> r_hat_E = to_earth(cu, su, cl, sl);
    const SphericalAxes<T> e = Igrf<T, N>::axes(r_hat_E);
    const SphericalField<T> b = model_.evaluate(e, a_over_r_);
    const Vec3<T> B_E = b.r * e.r_hat() + b.theta * e.theta_hat() + b.phi * e.phi_hat();
    const T Bn1 = cl * B_E(0) - sl * B_E(1), Bn2 = sl * B_E(0) + cl * B_E(1), Bn3 = B_E(2);  // B_N
    return Vec3<T>(-su * Bn1 + cos_i_ * cu * Bn2 + sin_i_ * cu * Bn3,  // X̂_N · B_N
                   -sin_i_ * Bn2 + cos_i_ * Bn3,                       // Ŷ_N · B_N
                   cu * Bn1 + cos_i_ * su * Bn2 + sin_i_ * su * Bn3);  // Ẑ_N · B_N
  }

  /// The last result and where it was formed (NaN: none yet, as NaN equals nothing).
  struct Memo {
    T u = std::numeric_limits<T>::quiet_NaN();  //!< [rad] argument of latitude
    T t = std::numeric_limits<T>::quiet_NaN();  //!< [s] time
    Vec3<T> B_O = Vec3<T>::Zero();              //!< [T] the field in orbital axes
    Vec3<T> dB_O_dt = Vec3<T>::Zero();          //!< [T/s] its rate (when has_rate)
    bool has_rate = false;                      //!< dB_O_dt was formed
  };

  Igrf<T, N> model_;       //!< the epoch's coefficients
  T radius_ = T(0);        //!< [m] R
  T a_over_r_ = T(0);      //!< [-] a / R (IGRF reference radius over the orbit's)
  T sin_i_ = T(0);         //!< [-] sin i
  T cos_i_ = T(1);         //!< [-] cos i
  T lambda0_ = T(0);       //!< [rad] λ at t = 0: θ(epoch) − Ω
  T cos_du_ = T(1);        //!< [-] cos(ω0 h)
  T sin_du_ = T(0);        //!< [-] sin(ω0 h)
  T cos_dl_ = T(1);        //!< [-] cos(ω_E h)
  T sin_dl_ = T(0);        //!< [-] sin(ω_E h)
  mutable Memo memo_;      //!< the last evaluation (the file comment)
};

}  // namespace attsim
