// plots.cpp — see plots.hpp.
#include "cli/plots.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

#include <csignal>

#include <spawn.h>
#include <sys/wait.h>
#include <time.h>  // nanosleep
#include <unistd.h>  // access, STDERR_FILENO, environ (glibc declares it for C++)

#include "cli/interrupt.hpp"

#ifndef ATTSIM_PLOTS_DIR
#error "ATTSIM_PLOTS_DIR must name host/plots (set by host/cli/CMakeLists.txt)"
#endif

namespace attsim::cli {
namespace {
constexpr const char* kDefaultPython = "/usr/bin/python3";  //!< the interpreter that sees Debian's matplotlib
constexpr int kNoMatplotlib = 3;                     //!< the scripts' exit status when matplotlib is missing
}  // namespace

bool draw_plot(const std::string& script, const std::string& csv, const std::string& png, std::string& note) {
  const std::string path = std::string(ATTSIM_PLOTS_DIR) + "/" + script;
  const char* env = std::getenv("ATTSIM_PYTHON");
  const std::string python = env && *env ? env : kDefaultPython;
  std::error_code ec;
  if (access(python.c_str(), X_OK) != 0) {
    note = "plot skipped: " + python + " not found (Debian: apt-get install python3-matplotlib)";
    return false;
  }
  if (!std::filesystem::exists(path, ec)) {
    note = "plot skipped: " + path + " not found";
    return false;
  }
  std::vector<std::string> args = {python, path, csv, png};
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, STDERR_FILENO, STDOUT_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, python.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    note = "plot skipped: cannot start " + python + " (" + std::strerror(rc) + ")";
    return false;
  }
  // A signal that asks this process to stop is passed on to the script (which then removes its
  // temporary), and the script is waited for, so that no temporary outlives the verb.
  int status = 0;
  bool passed_on = false;
  for (;;) {
    const pid_t done = waitpid(pid, &status, WNOHANG);
    if (done == pid || (done < 0 && errno != EINTR)) break;
    if (interrupt_signal() != 0 && !passed_on) {
      kill(pid, SIGTERM);
      passed_on = true;
    }
    const timespec poll{0, 20'000'000};  // 20 ms
    nanosleep(&poll, nullptr);
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  if (interrupt_signal() != 0) {
    note = "plot not drawn: interrupted by " + signal_name(interrupt_signal());
  } else if (WIFEXITED(status) && WEXITSTATUS(status) == kNoMatplotlib) {
    note = "plot skipped: matplotlib is not available to " + python + " (Debian: apt-get install python3-matplotlib)";
  } else {
    note = "plot skipped: " + script + " failed";
  }
  return false;
}

bool draw_plot_if(const std::string& verb, bool wanted, const std::string& script, const std::string& csv,
                  const std::string& png, std::string& note) {
  const bool drawn = wanted && draw_plot(script, csv, png, note);
  std::error_code ec;
  if (!drawn && std::filesystem::exists(png, ec))
    std::fprintf(stderr, "attsim %s: %s is an earlier run's plot, not redrawn\n", verb.c_str(), png.c_str());
  return drawn;
}

}  // namespace attsim::cli
