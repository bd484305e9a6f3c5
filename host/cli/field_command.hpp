// field_command.hpp — `attsim field`: its options and the verb (field_command.cpp).
// main.cpp maps the command line onto the options; a verb that fails ends through fail() (cli_support.hpp).
#pragma once

#include <string>

namespace attsim::cli {

/// What `attsim field` was given, with the defaults of an omitted option.
struct FieldOptions {
  double lat_deg = 0.0;     //!< [deg] latitude (geodetic unless geocentric)
  double lon_deg = 0.0;     //!< [deg] east longitude
  double alt_m = 0.0;       //!< [m] height above the ellipsoid (or the reference sphere)
  std::string date;         //!< ISO 8601 UTC
  bool geocentric = false;  //!< geocentric latitude and altitude above the reference sphere
  int degree = 13;          //!< [-] truncation degree, 1..13
  bool json = false;        //!< one JSON object
};

/// Runs `attsim field` as `o` says.
void run_field(const FieldOptions& o);

}  // namespace attsim::cli
