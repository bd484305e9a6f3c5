// interrupt.cpp — see interrupt.hpp.
#include "cli/interrupt.hpp"

#include <csignal>

#include <signal.h>  // sigaction
#include <time.h>    // clock_gettime

#include "cli/cli_support.hpp"

namespace attsim::cli {
namespace {

volatile std::sig_atomic_t g_signal = 0;  //!< the signal that asked to stop, 0 when none
timespec g_first{};  //!< when it came (CLOCK_MONOTONIC); touched by the handler alone, which the mask serialises

/// [ns] a repeat that comes sooner than this after the first is a copy of it: GNU timeout, for one, signals
/// the process and then its whole process group, so the process gets two at once.
constexpr long long kRepeatWindowNs = 1000000000LL;

long long nanoseconds(const timespec& t) noexcept { return static_cast<long long>(t.tv_sec) * 1000000000LL + t.tv_nsec; }

// Async-signal-safe throughout: clock_gettime, sigaction and raise are, and the rest is arithmetic.
extern "C" void on_interrupt(int signal_number) {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  if (g_signal == 0) {
    g_signal = signal_number;
    g_first = now;
    return;
  }
  if (nanoseconds(now) - nanoseconds(g_first) < kRepeatWindowNs) return;  // a copy of the first
  // A later one: the default action, at once.
  struct sigaction fallback {};
  fallback.sa_handler = SIG_DFL;
  sigemptyset(&fallback.sa_mask);
  sigaction(signal_number, &fallback, nullptr);
  raise(signal_number);
}

}  // namespace

void install_interrupt_handlers() noexcept {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  // Both signals blocked while the handler runs, so that it never runs twice at once.
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);
  sigaddset(&action.sa_mask, SIGTERM);
  // SA_RESTART: a write the signal interrupts goes on (stdio would otherwise drop buffered rows on EINTR);
  // waits poll instead.
  action.sa_flags = SA_RESTART;
  for (const int s : {SIGINT, SIGTERM}) {
    struct sigaction old {};
    // A signal ignored from the start stays ignored (a background job of a script ignores SIGINT).
    if (sigaction(s, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    sigaction(s, &action, nullptr);
  }
}

int interrupt_signal() noexcept { return g_signal; }

std::string signal_name(int signal_number) {
  if (signal_number == SIGINT) return "SIGINT";
  if (signal_number == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal_number);
}

void fail_if_interrupted(const std::string& verb, const std::string& written) {
  const int s = interrupt_signal();
  if (s != 0) fail(verb, "interrupted by " + signal_name(s) + "; " + written, 128 + s);
}

}  // namespace attsim::cli
