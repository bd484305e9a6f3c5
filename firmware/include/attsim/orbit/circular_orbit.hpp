// attsim/orbit/circular_orbit.hpp — the given ("restricted") circular orbit: ω0 and u(t).
//
// Frames (docs/model.md §1, §3): N inertial with N1 to the ascending node and N3 north; the orbital frame O
// has X along the velocity, Y along the orbit normal r × v, Z along the radius vector (outward), and
// rotates relative to N at ω0·Y with ω0 = sqrt(μ / R³). u(t) = u0 + ω0 t is the argument of latitude.
#pragma once

#include <cmath>

#include "attsim/core/constants.hpp"
#include "attsim/core/finite.hpp"
#include "attsim/core/status.hpp"

namespace attsim {

template <typename T> struct CircularOrbit {
  T radius = T(6878137.0);             //!< [m] orbit radius R
  T inclination = T(0);                //!< [rad] inclination i
  T arg_latitude0 = T(0);              //!< [rad] argument of latitude u at t = 0
  T mu = Constants<T>::earth_mu;       //!< [m^3/s^2] gravitational parameter

  /// Orbital rate ω0 = sqrt(μ / R³) [rad/s].
  T rate() const noexcept { return std::sqrt(mu / (radius * radius * radius)); }

  /// Argument of latitude u(t) = u0 + ω0 t [rad], with ω0 given (it is cached by callers).
  T arg_latitude(T omega0, T t) const noexcept { return arg_latitude0 + omega0 * t; }

  /// Checks finiteness, μ > 0 and R at or above the Earth's equatorial radius.
  Status validate() const noexcept {
    if (!is_finite(radius) || !is_finite(inclination) || !is_finite(arg_latitude0) || !is_finite(mu))
      return Status::non_finite_parameter;
    if (!(mu > T(0))) return Status::non_positive_gravity_constant;
    if (!(radius >= Constants<T>::earth_radius)) return Status::orbit_below_surface;
    return Status::ok;
  }
};

}  // namespace attsim
