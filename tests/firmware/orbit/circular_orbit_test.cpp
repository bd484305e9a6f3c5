// circular_orbit_test.cpp — ω0 from Kepler's third law, u(t), and the orbit's validation.
#include <cmath>

#include "attsim/orbit/circular_orbit.hpp"

#include "CppUTest/TestHarness.h"

TEST_GROUP(CircularOrbit){};

TEST(CircularOrbit, RateGivesTheKeplerPeriodAt500km) {
  attsim::CircularOrbit<double> o;
  o.radius = 6378137.0 + 500e3;
  // T = 2π sqrt(R³/μ) = 5676.98 s for R = 6878.137 km.
  const double period = 2.0 * M_PI / o.rate();
  DOUBLES_EQUAL(2.0 * M_PI * std::sqrt(std::pow(6878137.0, 3) / 3.986004418e14), period, 1e-9);
  DOUBLES_EQUAL(5676.98, period, 0.01);
}

TEST(CircularOrbit, ArgumentOfLatitudeAdvancesAtTheOrbitalRate) {
  attsim::CircularOrbit<double> o;
  o.arg_latitude0 = 0.25;
  DOUBLES_EQUAL(0.25 + 1e-3 * 100.0, o.arg_latitude(1e-3, 100.0), 1e-15);
}

TEST(CircularOrbit, RejectsRadiiBelowTheEarthAndBadNumbers) {
  attsim::CircularOrbit<double> o;
  o.radius = 6.0e6;
  CHECK(o.validate() == attsim::Status::orbit_below_surface);
  o.radius = 7.0e6;
  CHECK(o.validate() == attsim::Status::ok);
  o.mu = 0.0;
  CHECK(o.validate() == attsim::Status::non_positive_gravity_constant);
  o.mu = 3.9e14;
  o.inclination = static_cast<double>(NAN);
  CHECK(o.validate() == attsim::Status::non_finite_parameter);
}
