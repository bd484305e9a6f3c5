// interrupt_handler_test.cpp — the handler of host/cli/interrupt.hpp in a child process each: a signal is
// recorded, a copy of it within the repeat window is ignored, a later one ends the process at once.
#include "cli/interrupt.hpp"

#include <csignal>

#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "CppUTest/TestHarness.h"

namespace {

/// Runs body in a child with the handlers installed; the child's wait status.
template <typename F> int in_child(F body) {
  const pid_t pid = fork();
  if (pid == 0) {
    attsim::cli::install_interrupt_handlers();
    _exit(body());
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

void sleep_seconds(double s) {
  timespec t{static_cast<time_t>(s), static_cast<long>((s - static_cast<double>(static_cast<time_t>(s))) * 1e9)};
  while (nanosleep(&t, &t) != 0) {
  }
}

}  // namespace

TEST_GROUP(InterruptHandler){};

TEST(InterruptHandler, ASignalIsRecordedAndTheProcessGoesOn) {
  const int status = in_child([] {
    if (attsim::cli::interrupt_signal() != 0) return 2;
    raise(SIGTERM);
    return attsim::cli::interrupt_signal() == SIGTERM ? 0 : 3;
  });
  CHECK(WIFEXITED(status));
  LONGS_EQUAL(0, WEXITSTATUS(status));
}

TEST(InterruptHandler, ACopyOfTheSignalWithinASecondIsIgnored) {
  // As GNU timeout sends it: to the process, then to its process group.
  const int status = in_child([] {
    raise(SIGTERM);
    sleep_seconds(0.05);
    raise(SIGTERM);
    return attsim::cli::interrupt_signal() == SIGTERM ? 0 : 3;
  });
  CHECK_TEXT(WIFEXITED(status), "the copy ended the process");
  LONGS_EQUAL(0, WEXITSTATUS(status));
}

TEST(InterruptHandler, ASignalAfterTheWindowEndsTheProcessAtOnce) {
  const int status = in_child([] {
    raise(SIGINT);
    sleep_seconds(1.2);
    raise(SIGINT);
    return 0;  // not reached
  });
  CHECK(WIFSIGNALED(status));
  LONGS_EQUAL(SIGINT, WTERMSIG(status));
}
