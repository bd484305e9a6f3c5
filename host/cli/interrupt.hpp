// interrupt.hpp — SIGINT and SIGTERM as a request to stop: the verb ends at its next check, cleanly.
//
// The handler does one thing, async-signal-safe: it stores the signal's number in a volatile
// std::sig_atomic_t. The run loops poll interrupt_signal() and the verb then unwinds through fail(), so
// every AtomicFile's destructor removes its temporary and the last line on stderr says what was written.
// The exit status is 128 + the signal's number (130 for SIGINT, 143 for SIGTERM), the status a shell
// reports for a process the signal ended. A further SIGINT or SIGTERM within a second of the first is
// taken as a copy of it and ignored (GNU timeout signals the process and then its process group); one
// after that takes the signal's default action and ends the process at once (for a stage that does not
// poll, such as the reference integration).
#pragma once

#include <string>

namespace attsim::cli {

/// Installs the handler for SIGINT and SIGTERM (once, at start-up); a signal the process was started
/// with ignored stays ignored, as a shell's background jobs expect.
void install_interrupt_handlers() noexcept;

/// The signal that asked the process to stop, or 0 when none did.
int interrupt_signal() noexcept;

/// "SIGINT", "SIGTERM" or "signal N".
std::string signal_name(int signal_number);

/// When a signal asked the process to stop, fails the verb with status 128 + signal and the reason
/// "interrupted by SIGxxx; <written>", where `written` says truthfully what was written (by default,
/// that nothing was). Returns normally otherwise.
void fail_if_interrupted(const std::string& verb, const std::string& written = "nothing was written");

}  // namespace attsim::cli
