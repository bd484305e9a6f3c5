// progress_bar.cpp — see progress_bar.hpp.
#include "cli/progress_bar.hpp"

#include <cmath>
#include <cstdio>
#include <unistd.h>

namespace attsim::cli {

ProgressBar::ProgressBar(std::string label, bool enabled)
    : label_(std::move(label)), active_(enabled && isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(std::uint64_t done, std::uint64_t total, const std::string& detail) {
  if (!active_ || total == 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - start_ < std::chrono::milliseconds(500) || now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const double f = static_cast<double>(done) / static_cast<double>(total);
  const int width = 40, filled = static_cast<int>(std::lround(f * width));
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(static_cast<std::size_t>(width), '.');
  std::fprintf(stderr, "\r%s [%s] %5.1f%%%s%s\033[K", label_.c_str(), bar.c_str(), 100.0 * f, detail.empty() ? "" : "  ",
               detail.c_str());
  std::fflush(stderr);
  drawn_ = true;
}

std::string ProgressBar::eta(std::uint64_t done, std::uint64_t total, double elapsed_s) {
  if (done == 0 || done > total) return "ETA --";
  const double left = elapsed_s * static_cast<double>(total - done) / static_cast<double>(done);
  const auto s = static_cast<unsigned long long>(std::llround(left));
  char buf[48];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "ETA %llu:%02llu:%02llu", s / 3600, s / 60 % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "ETA %llu:%02llu", s / 60, s % 60);
  }
  return buf;
}

double ProgressBar::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressBar::finish() {
  if (!drawn_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace attsim::cli
