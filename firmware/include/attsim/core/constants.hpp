// attsim/core/constants.hpp — physical constants, SI units.
#pragma once

namespace attsim {

template <typename T> struct Constants {
  static constexpr T earth_mu = T(3.986004418e14);          //!< [m^3/s^2] Earth's gravitational parameter
  static constexpr T earth_radius = T(6378137.0);           //!< [m] Earth's equatorial radius (WGS-84)
  static constexpr T dipole_equatorial_field = T(29404.8e-9);  //!< [T] |g10| of IGRF-2020
  static constexpr T dipole_reference_radius = T(6371.2e3);    //!< [m] IGRF reference radius
  static constexpr T vacuum_permeability = T(1.25663706212e-6);  //!< [H/m] μ0
  static constexpr T pi = T(3.14159265358979323846264338327950288L);  //!< π
  static constexpr T inv_two_pi = T(0.159154943091895335768883763372514362L);  //!< 1/(2π)
};

}  // namespace attsim
