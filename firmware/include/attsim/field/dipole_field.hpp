// attsim/field/dipole_field.hpp — the centred, axis-aligned geomagnetic dipole (docs/model.md §4).
//
// In orbital components on a circular orbit of radius R, inclination i, argument of latitude u:
//   B_O = B_e (R_ref / R)³ · (sin i cos u, cos i, −2 sin i sin u)      [T], axes (X, Y, Z)
// On a prograde equatorial orbit B_O = B_e (R_ref/R)³ Ŷ is constant in O. With u̇ = ω0, the rate of the
// orbital components is dB_O/dt = B_e (R_ref/R)³ ω0 · (−sin i sin u, 0, −2 sin i cos u)   [T/s].
#pragma once

#include <cmath>

#include "attsim/core/constants.hpp"
#include "attsim/core/finite.hpp"
#include "attsim/core/status.hpp"
#include "attsim/core/types.hpp"
#include "attsim/math/angle_reduction.hpp"
#include "attsim/orbit/circular_orbit.hpp"

namespace attsim {

template <typename T> struct DipoleFieldParams {
  T equatorial = Constants<T>::dipole_equatorial_field;         //!< [T] B_e, equatorial surface field
  T reference_radius = Constants<T>::dipole_reference_radius;   //!< [m] R_ref

  Status validate() const noexcept {
    if (!is_finite(equatorial) || !is_finite(reference_radius)) return Status::non_finite_parameter;
    if (!(reference_radius > T(0))) return Status::non_positive_field_radius;
    return Status::ok;
  }
};

/// The dipole evaluated on one orbit: magnitudes and trigonometry of i are computed once at set-up.
/// It is the default field policy of AttitudeDynamics (the calls taking a time t are that interface;
/// the dipole does not depend on t; field/igrf_field.hpp is the other policy).
template <typename T> class DipoleField {
 public:
  using Params = DipoleFieldParams<T>;  //!< the policy's parameters (SimulatorParams::field)
  static constexpr bool rate_normal_is_zero = true;  //!< dB_O/dt has no Ŷ component (B_Y = B0 cos i)

  DipoleField() = default;

  /// The policy's set-up: the dipole on `orbit` (radius and inclination).
  void set(const Params& p, const CircularOrbit<T>& orbit) noexcept {
    *this = DipoleField(p, orbit.radius, orbit.inclination);
  }

  /// B_O [T] at argument of latitude u [rad]; the time [s] is not read.
  Vec3<T> orbital(T u, T /*t*/) const noexcept { return orbital(u); }

  /// orbital_and_rate(u, omega0, ...); the time [s] is not read.
  void orbital_and_rate(T u, T /*t*/, T omega0, Vec3<T>& B_O, Vec3<T>& dB_O_dt) const noexcept {
    orbital_and_rate(u, omega0, B_O, dB_O_dt);
  }

  /// Precomputes B0 = B_e (R_ref/R)³ and sin i, cos i for the given orbit radius [m] and inclination [rad].
  DipoleField(const DipoleFieldParams<T>& p, T radius, T inclination) noexcept
      : b0_(p.equatorial * cube(p.reference_radius / radius)),
        sin_i_(std::sin(inclination)),
        cos_i_(std::cos(inclination)),
        constant_in_orbit_frame_(sin_i_ == T(0) || std::fabs(sin_i_) < Eigen::NumTraits<T>::epsilon()) {}

  /// B_O [T] at argument of latitude u [rad].
  Vec3<T> orbital(T u) const noexcept {
    if (constant_in_orbit_frame_) return Vec3<T>(T(0), b0_ * cos_i_, T(0));
    const T v = reduce_angle(u);
    return Vec3<T>(b0_ * sin_i_ * std::cos(v), b0_ * cos_i_, T(-2) * b0_ * sin_i_ * std::sin(v));
  }

  /// B_O [T] and its rate dB_O/dt [T/s] at argument of latitude u [rad] on an orbit of rate ω0 [rad/s]
  /// (one sine and one cosine for both).
  void orbital_and_rate(T u, T omega0, Vec3<T>& B_O, Vec3<T>& dB_O_dt) const noexcept {
    if (constant_in_orbit_frame_) {
      B_O = Vec3<T>(T(0), b0_ * cos_i_, T(0));
      dB_O_dt.setZero();
      return;
    }
    const T v = reduce_angle(u);
    const T c = std::cos(v), s = std::sin(v);
    const T b = b0_ * sin_i_;
    B_O = Vec3<T>(b * c, b0_ * cos_i_, T(-2) * b * s);
    const T bw = b * omega0;
    dB_O_dt = Vec3<T>(-bw * s, T(0), T(-2) * bw * c);
  }

  /// True when the field does not rotate in O (i = 0 or 180°): the Jacobi integral then exists.
  bool constant_in_orbit_frame() const noexcept { return constant_in_orbit_frame_; }

  /// Field magnitude scale B0 = B_e (R_ref/R)³ [T].
  T magnitude_scale() const noexcept { return b0_; }

 private:
  static T cube(T x) noexcept { return x * x * x; }

  T b0_ = T(0);                          //!< [T] B_e (R_ref/R)³
  T sin_i_ = T(0);                       //!< [-] sin i
  T cos_i_ = T(1);                       //!< [-] cos i
  bool constant_in_orbit_frame_ = true;  //!< sin i == 0 to working precision
};

}  // namespace attsim
