// number_text.hpp — numbers in messages: the shortest text that reads back to the same double.
#pragma once

#include <charconv>
#include <string>

namespace attsim::host {

/// The shortest decimal text that reads back to x exactly (180 → "180", 0.1 → "0.1", 1e-7 → "1e-07").
inline std::string number_text(double x) {
  char buf[32];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

}  // namespace attsim::host
