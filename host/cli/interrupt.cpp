// interrupt.cpp — see interrupt.hpp.
#include "cli/interrupt.hpp"

#include <csignal>

#include <signal.h>  // sigaction

#include "cli/cli_support.hpp"

namespace attsim::cli {
namespace {

volatile std::sig_atomic_t g_signal = 0;  //!< the signal that asked to stop, 0 when none

extern "C" void on_interrupt(int signal_number) { g_signal = signal_number; }

}  // namespace

void install_interrupt_handlers() noexcept {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  // SA_RESETHAND: a second signal of the same kind gets the default action. SA_RESTART: a write the
  // signal interrupts goes on (stdio would otherwise drop buffered rows on EINTR); waits poll instead.
  action.sa_flags = static_cast<int>(SA_RESETHAND | SA_RESTART);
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
