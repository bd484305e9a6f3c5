// wgs84.hpp — geodetic coordinates on the WGS 84 ellipsoid and the local north-east-down axes.
//
// Earth-fixed axes E (E1 to the Greenwich meridian in the equator, E3 north). A point of geodetic
// latitude φ, longitude λ and height h above the ellipsoid (a = 6378137 m, f = 1/298.257223563):
//   N = a / sqrt(1 − e² sin² φ),  r_E = ((N + h) cos φ cos λ, (N + h) cos φ sin λ, (N (1 − e²) + h) sin φ).
// The north, east and down axes of a latitude φ (geodetic, or geocentric on a sphere) and longitude λ:
//   n = (−sin φ cos λ, −sin φ sin λ, cos φ),  e = (−sin λ, cos λ, 0),  d = −(cos φ cos λ, cos φ sin λ, sin φ).
#pragma once

#include <cmath>

#include "attsim/core/types.hpp"

namespace attsim::host {

struct Wgs84 {
  static constexpr double semi_major_axis = 6378137.0;        //!< [m] a
  static constexpr double flattening = 1.0 / 298.257223563;   //!< [-] f
  static constexpr double e2 = flattening * (2.0 - flattening);  //!< [-] first eccentricity squared
};

/// Earth-fixed position [m] of geodetic latitude, longitude [rad] and ellipsoidal height [m].
inline Vec3<double> geodetic_to_earth_fixed(double lat, double lon, double height) {
  const double s = std::sin(lat), c = std::cos(lat);
  const double n = Wgs84::semi_major_axis / std::sqrt(1.0 - Wgs84::e2 * s * s);
  return Vec3<double>((n + height) * c * std::cos(lon), (n + height) * c * std::sin(lon),
                      (n * (1.0 - Wgs84::e2) + height) * s);
}

/// North, east, down unit vectors (Earth-fixed axes) at latitude lat and longitude lon [rad].
struct NedAxes {
  Vec3<double> north, east, down;
};

inline NedAxes ned_axes(double lat, double lon) {
  const double sp = std::sin(lat), cp = std::cos(lat), sl = std::sin(lon), cl = std::cos(lon);
  return NedAxes{Vec3<double>(-sp * cl, -sp * sl, cp), Vec3<double>(-sl, cl, 0.0),
                 Vec3<double>(-cp * cl, -cp * sl, -sp)};
}

}  // namespace attsim::host
