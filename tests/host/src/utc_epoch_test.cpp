// utc_epoch_test.cpp — ISO 8601 UTC parsing and decimal years against dates counted by hand.
#include <string>

#include "utc_epoch.hpp"

#include "CppUTest/TestHarness.h"

using attsim::host::parse_utc_epoch;
using attsim::host::UtcEpoch;

namespace {
double year_of(const char* text) {
  UtcEpoch e;
  std::string error;
  CHECK_TEXT(parse_utc_epoch(text, e, error), error.c_str());
  return e.decimal_year();
}

std::string error_of(const char* text) {
  UtcEpoch e;
  e.year = 1234;
  std::string error;
  CHECK(!parse_utc_epoch(text, e, error));
  LONGS_EQUAL(1234, e.year);  // unchanged
  return error;
}
}  // namespace

TEST_GROUP(UtcEpoch){};

TEST(UtcEpoch, DecimalYearCountsTheSecondsOfThatYear) {
  DOUBLES_EQUAL(2025.0, year_of("2025-01-01"), 0.0);
  // 2024 is a leap year: 2 July 00:00 is 183 days in, half of 366.
  DOUBLES_EQUAL(2024.5, year_of("2024-07-02T00:00:00Z"), 1e-12);
  // 2025 is not: 2 July 12:00 is 182.5 days in, half of 365.
  DOUBLES_EQUAL(2025.5, year_of("2025-07-02T12:00"), 1e-12);
  DOUBLES_EQUAL(1900.0 + (59.0 * 86400 + 3600 + 120 + 3.25) / (365.0 * 86400), year_of("1900-03-01T01:02:03.25"),
                1e-12);  // 1900 is not a leap year
  DOUBLES_EQUAL(2000.0 + 59.0 / 366.0, year_of("2000-02-29"), 1e-12);  // 2000 is
}

TEST(UtcEpoch, DaysSinceJ2000CountFromNoonOnTheFirstOfJanuary2000) {
  UtcEpoch e;
  std::string error;
  CHECK(parse_utc_epoch("2000-01-01T12:00:00Z", e, error));
  DOUBLES_EQUAL(0.0, e.days_since_j2000(), 0.0);
  CHECK(parse_utc_epoch("2001-01-01T12:00:00Z", e, error));
  DOUBLES_EQUAL(366.0, e.days_since_j2000(), 0.0);
  CHECK(parse_utc_epoch("1999-12-31T00:00:00Z", e, error));
  DOUBLES_EQUAL(-1.5, e.days_since_j2000(), 0.0);
}

TEST(UtcEpoch, MalformedOrImpossibleTimesAreRefusedWithTheReason) {
  CHECK(error_of("2025-02-29").find("day 29") != std::string::npos);
  CHECK(error_of("2025-13-01").find("month 13") != std::string::npos);
  CHECK(error_of("2025-01-01T24:00").find("time of day") != std::string::npos);
  CHECK(error_of("2025-01-01T10:00+02:00").find("no offset") != std::string::npos);
  CHECK(error_of("20250101").find("ISO 8601") != std::string::npos);
  CHECK(error_of("2025-01-01T10:00:05.").find("ISO 8601") != std::string::npos);
  CHECK(error_of("").find("ISO 8601") != std::string::npos);
}
