// field_command.cpp — `attsim field --lat DEG --lon DEG --alt M --date ISO8601 [--geocentric]
// [--degree N] [--json]`: the IGRF-14 field at one point (docs/field.md).
//
// By default the latitude is geodetic and the altitude the height above the WGS 84 ellipsoid, and
// north, east, down are the local geodetic axes (as geomagnetic tables give them); with --geocentric the
// latitude is geocentric, the altitude is above the sphere of the IGRF reference radius 6371.2 km, and
// the axes are the geocentric ones (north = −B_θ, east = B_φ, down = −B_r). The epoch is the decimal year
// of the UTC time (utc_epoch.hpp). Prints north, east, down and total [nT], declination and inclination;
// --json prints one object with the keys north_nT, east_nT, down_nT, total_nT and the inputs.
#include "cli/field_command.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "attsim/field/igrf.hpp"
#include "cli/cli_support.hpp"
#include "cli/json_writer.hpp"
#include "status_message.hpp"
#include "utc_epoch.hpp"
#include "wgs84.hpp"

namespace attsim::cli {
namespace {

/// B_E [T] at r_E [m] for the decimal year, with the model truncated at `degree` (1..13).
template <int N> Vec3<double> field_at(double year, const Vec3<double>& r_E) {
  Igrf<double, N> model;
  const Status s = model.init(year);
  if (s != Status::ok) {
    fail("field", "--date: " + std::string(host::status_message(s)) + " (" + status_name(s) + ")");
  }
  return model.earth_fixed(r_E);
}

/// The field of the model of degree `degree`, one of 1..N (the caller has checked it).
template <int N> Vec3<double> field_of_degree(int degree, double year, const Vec3<double>& r_E) {
  if constexpr (N > 1) {
    if (degree < N) return field_of_degree<N - 1>(degree, year, r_E);
  }
  return field_at<N>(year, r_E);
}

}  // namespace

void run_field(const FieldOptions& o) {
  if (!std::isfinite(o.lat_deg) || std::fabs(o.lat_deg) > 90.0) fail("field", "--lat: must be within -90 to 90 degrees");
  if (!std::isfinite(o.lon_deg)) fail("field", "--lon: must be a finite number of degrees");
  if (!std::isfinite(o.alt_m) || o.alt_m < -10e3) {
    fail("field", "--alt: must be a finite height of at least -10 km (the model holds above the Earth's surface)");
  }
  host::UtcEpoch epoch;
  std::string error;
  if (!host::parse_utc_epoch(o.date, epoch, error)) fail("field", "--date: " + error);
  const double year = epoch.decimal_year();

  const double d2r = M_PI / 180.0;
  const double lat = o.lat_deg * d2r, lon = o.lon_deg * d2r;
  const Vec3<double> r_E =
      o.geocentric
          ? (Igrf<double, 1>::reference_radius + o.alt_m) *
                Vec3<double>(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat))
          : host::geodetic_to_earth_fixed(lat, lon, o.alt_m);
  const Vec3<double> b_nT =
      1e9 * field_of_degree<igrf14::max_degree>(o.degree, year, r_E);
  const host::NedAxes ned = host::ned_axes(lat, lon);
  const double north = b_nT.dot(ned.north), east = b_nT.dot(ned.east), down = b_nT.dot(ned.down);
  const double total = b_nT.norm();
  const double declination = std::atan2(east, north) / d2r;
  const double inclination = std::atan2(down, std::hypot(north, east)) / d2r;

  if (o.json) {
    JsonObject j;
    j.add("north_nT", north).add("east_nT", east).add("down_nT", down).add("total_nT", total);
    j.add("declination_deg", declination).add("inclination_deg", inclination);
    j.add("decimal_year", year).add("degree", static_cast<std::uint64_t>(o.degree));
    j.add("latitude", o.geocentric ? "geocentric" : "geodetic");
    j.add("lat_deg", o.lat_deg).add("lon_deg", o.lon_deg).add("alt_m", o.alt_m);
    std::fputs(j.str().c_str(), stdout);
    return;
  }
  std::printf("IGRF-14 degree %d at %.6f (%s), %s latitude %.6f deg, longitude %.6f deg, altitude %.3f m\n",
              o.degree, year, o.date.c_str(), o.geocentric ? "geocentric" : "geodetic", o.lat_deg, o.lon_deg,
              o.alt_m);
  std::printf("  north   %12.3f nT\n  east    %12.3f nT\n  down    %12.3f nT\n  total   %12.3f nT\n", north, east,
              down, total);
  std::printf("  declination %.4f deg, inclination %.4f deg\n", declination, inclination);
}

}  // namespace attsim::cli
