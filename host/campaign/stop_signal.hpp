// stop_signal.hpp — SIGINT and SIGTERM as a request to stop a campaign at the next run boundary.
//
// While a StopOnSignal is alive, either signal sets stop_requested() (the handler only stores to a
// lock-free atomic, which is async-signal-safe); the workers finish or abandon the run in flight,
// flush their shards and return, and the verb writes a resumable manifest. The previous handlers are
// restored when it goes out of scope.
#pragma once

#include <atomic>

namespace attsim::campaign {

class StopOnSignal {
 public:
  StopOnSignal();
  ~StopOnSignal();
  StopOnSignal(const StopOnSignal&) = delete;
  StopOnSignal& operator=(const StopOnSignal&) = delete;

  /// The flag the workers poll.
  static const std::atomic<bool>& flag() noexcept;

  /// The signal that asked to stop, 0 when none did.
  static int signal_number() noexcept;
};

}  // namespace attsim::campaign
