// progress_bar.hpp — a progress bar on stderr for long runs, only when stderr is a terminal.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace attsim::cli {

class ProgressBar {
 public:
  /// A bar labelled `label`; shown only if `enabled`, stderr is a terminal and the run lasts > 0.5 s.
  ProgressBar(std::string label, bool enabled);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Reports `done` of `total` units of work (redraws at most ten times a second); `detail`, when
  /// given, follows the percentage (e.g. "12/50 runs, 1 failed, ETA 0:42").
  void update(std::uint64_t done, std::uint64_t total, const std::string& detail = std::string());

  /// The estimated time left after `done` of `total` in `elapsed_s`, as "ETA m:ss" ("ETA --" at 0).
  static std::string eta(std::uint64_t done, std::uint64_t total, double elapsed_s);

  /// Seconds since the bar was made.
  double elapsed_s() const;

  /// Erases the bar (also done by the destructor).
  void finish();

 private:
  std::string label_;
  bool active_ = false;   //!< stderr is a terminal and the bar is wanted
  bool drawn_ = false;    //!< something is on the line
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace attsim::cli
