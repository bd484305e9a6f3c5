// utc_epoch.hpp — ISO 8601 UTC dates and times, and the decimal year the field models take.
//
// Accepted: YYYY-MM-DD, YYYY-MM-DDTHH:MM, YYYY-MM-DDTHH:MM:SS and YYYY-MM-DDTHH:MM:SS.fff…, each with an
// optional trailing Z (UTC is the only time scale; no offsets). Decimal year = year + (seconds since
// 1 January 00:00 UTC) / (seconds in that year), with 86,400 s per day (leap seconds are not counted).
#pragma once

#include <cctype>
#include <cstdlib>
#include <string>

namespace attsim::host {

/// True for a Gregorian leap year.
inline bool is_leap_year(int year) noexcept { return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0; }

/// A calendar instant in UTC.
struct UtcEpoch {
  int year = 2000, month = 1, day = 1;  //!< Gregorian calendar date
  int hour = 0, minute = 0;             //!< [h], [min]
  double second = 0.0;                  //!< [s] 0 <= second < 60

  /// Days since 1 January of the year (0 on 1 January).
  int day_of_year() const noexcept;
  /// Seconds since 1 January 00:00 UTC of the year [s].
  double seconds_into_year() const noexcept;
  /// year + seconds_into_year() / seconds in the year.
  double decimal_year() const noexcept;
  /// Days since 2000-01-01 12:00 UTC (the J2000 epoch on the UTC scale) [d].
  double days_since_j2000() const noexcept;
};


namespace utc_detail {

inline constexpr int kDaysBeforeMonth[12] = {0, 31, 59, 90, 120, 151, 181, 212, 243, 273, 304, 334};

inline int days_in_month(int year, int month) noexcept {
  static constexpr int days[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return month == 2 && is_leap_year(year) ? 29 : days[month - 1];
}

/// Reads exactly `digits` decimal digits at text[pos]; false if any is missing.
inline bool read_digits(const std::string& text, std::size_t& pos, int digits, int& value) {
  value = 0;
  for (int i = 0; i < digits; ++i, ++pos) {
    if (pos >= text.size() || !std::isdigit(static_cast<unsigned char>(text[pos]))) return false;
    value = value * 10 + (text[pos] - '0');
  }
  return true;
}

inline bool expect(const std::string& text, std::size_t& pos, char c) {
  if (pos >= text.size() || text[pos] != c) return false;
  ++pos;
  return true;
}

}  // namespace utc_detail

inline int UtcEpoch::day_of_year() const noexcept {
  return utc_detail::kDaysBeforeMonth[month - 1] + (month > 2 && is_leap_year(year) ? 1 : 0) + day - 1;
}

inline double UtcEpoch::seconds_into_year() const noexcept {
  return 86400.0 * day_of_year() + 3600.0 * hour + 60.0 * minute + second;
}

inline double UtcEpoch::decimal_year() const noexcept {
  return year + seconds_into_year() / (86400.0 * (is_leap_year(year) ? 366 : 365));
}

inline double UtcEpoch::days_since_j2000() const noexcept {
  long days = 0;  // whole days from 2000-01-01 to 1 January of `year`
  for (int y = 2000; y < year; ++y) days += is_leap_year(y) ? 366 : 365;
  for (int y = year; y < 2000; ++y) days -= is_leap_year(y) ? 366 : 365;
  return static_cast<double>(days) + seconds_into_year() / 86400.0 - 0.5;
}

/// Parses `text` into `out`; on failure returns false, leaves `out` unchanged and sets `error` to a
/// sentence saying what is wrong (e.g. "month 13 is not 1 to 12").
inline bool parse_utc_epoch(const std::string& text, UtcEpoch& out, std::string& error) {
  const std::string form = "expected an ISO 8601 UTC time YYYY-MM-DD[THH:MM[:SS[.fff]]][Z]";
  UtcEpoch e;
  std::size_t pos = 0;
  if (!utc_detail::read_digits(text, pos, 4, e.year) || !utc_detail::expect(text, pos, '-') || !utc_detail::read_digits(text, pos, 2, e.month) ||
      !utc_detail::expect(text, pos, '-') || !utc_detail::read_digits(text, pos, 2, e.day)) {
    error = "'" + text + "': " + form;
    return false;
  }
  if (pos < text.size() && text[pos] == 'T') {
    ++pos;
    if (!utc_detail::read_digits(text, pos, 2, e.hour) || !utc_detail::expect(text, pos, ':') || !utc_detail::read_digits(text, pos, 2, e.minute)) {
      error = "'" + text + "': " + form;
      return false;
    }
    if (pos < text.size() && text[pos] == ':') {
      ++pos;
      int whole = 0;
      if (!utc_detail::read_digits(text, pos, 2, whole)) {
        error = "'" + text + "': " + form;
        return false;
      }
      e.second = whole;
      if (pos < text.size() && text[pos] == '.') {
        const std::size_t start = pos;
        ++pos;
        while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos]))) ++pos;
        if (pos == start + 1) {
          error = "'" + text + "': " + form;
          return false;
        }
        e.second += std::strtod(text.substr(start, pos - start).c_str(), nullptr);
      }
    }
  }
  if (pos < text.size() && text[pos] == 'Z') ++pos;
  if (pos != text.size()) {
    error = "'" + text + "': " + form + " (UTC only, no offset)";
    return false;
  }
  if (e.month < 1 || e.month > 12) {
    error = "'" + text + "': month " + std::to_string(e.month) + " is not 1 to 12";
    return false;
  }
  if (e.day < 1 || e.day > utc_detail::days_in_month(e.year, e.month)) {
    error = "'" + text + "': day " + std::to_string(e.day) + " is not in month " + std::to_string(e.month) + " of " +
            std::to_string(e.year);
    return false;
  }
  if (e.hour > 23 || e.minute > 59 || !(e.second < 60.0)) {
    error = "'" + text + "': the time of day is not within 00:00:00 to 23:59:59.999…";
    return false;
  }
  out = e;
  return true;
}

}  // namespace attsim::host
