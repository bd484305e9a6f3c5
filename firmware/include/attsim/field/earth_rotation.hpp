// attsim/field/earth_rotation.hpp — the Earth rotation angle (ERA), the Earth-fixed frame's angle in space.
//
// θ(D) = 2π (0.7790572732640 + 1.00273781191135448 D),  D = JD(UT1) − 2451545.0  [d]     (IERS 2010, eq. 5.15)
// attsim takes UT1 ≈ UTC (|UT1 − UTC| < 0.9 s, i.e. < 6.6e-5 rad of θ) and ignores precession, nutation and
// polar motion: the inertial frame is the CIO-based one of date, the Earth-fixed frame E turns about its
// pole at the constant rate dθ/dt = earth_rotation_rate (docs/field.md).
#pragma once

#include <cmath>

#include "attsim/core/constants.hpp"

namespace attsim {

/// [rad/s] dθ/dt = 2π · 1.00273781191135448 / 86400 s.
template <typename T> inline constexpr T earth_rotation_rate = T(7.2921151467069799e-5L);

/// The ERA θ [rad] in [0, 2π) at whole_days + day_fraction days since J2000.0 (JD 2451545.0, UT1).
/// The whole days drop out of θ except through the 0.0027378… term, so the split keeps the day fraction's
/// precision (seconds) however far from J2000.
template <typename T> inline T earth_rotation_angle(long whole_days, T day_fraction) noexcept {
  const T days = T(whole_days) + day_fraction;
  T turns = T(0.7790572732640L) + day_fraction + T(0.00273781191135448L) * days;
  turns -= std::floor(turns);
  return T(2) * Constants<T>::pi * turns;
}

}  // namespace attsim
