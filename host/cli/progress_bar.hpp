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

  /// Reports `done` of `total` units of work (redraws at most ten times a second).
  void update(std::uint64_t done, std::uint64_t total);

  /// Erases the bar (also done by the destructor).
  void finish();

 private:
  std::string label_;
  bool active_ = false;   //!< stderr is a terminal and the bar is wanted
  bool drawn_ = false;    //!< something is on the line
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace attsim::cli
