// plots.cpp — see plots.hpp.
#include "cli/plots.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <vector>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#ifndef ATTSIM_PLOTS_DIR
#error "ATTSIM_PLOTS_DIR must name host/plots (set by host/cli/CMakeLists.txt)"
#endif

extern char** environ;

namespace attsim::cli {
namespace {
constexpr const char* kPython = "/usr/bin/python3";  //!< the interpreter that sees Debian's matplotlib
constexpr int kNoMatplotlib = 3;                     //!< the scripts' exit status when matplotlib is missing
}  // namespace

bool draw_plot(const std::string& script, const std::string& csv, const std::string& png, std::string& note) {
  const std::string path = std::string(ATTSIM_PLOTS_DIR) + "/" + script;
  std::error_code ec;
  if (access(kPython, X_OK) != 0) {
    note = std::string("plot skipped: ") + kPython + " not found (Debian: apt-get install python3-matplotlib)";
    return false;
  }
  if (!std::filesystem::exists(path, ec)) {
    note = "plot skipped: " + path + " not found";
    return false;
  }
  std::vector<std::string> args = {kPython, path, csv, png};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, STDERR_FILENO, STDOUT_FILENO);
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, kPython, &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    note = std::string("plot skipped: cannot start ") + kPython + " (" + std::strerror(rc) + ")";
    return false;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  if (WIFEXITED(status) && WEXITSTATUS(status) == kNoMatplotlib) {
    note = "plot skipped: matplotlib is not available to /usr/bin/python3 (Debian: apt-get install python3-matplotlib)";
  } else {
    note = "plot skipped: " + script + " failed";
  }
  return false;
}

}  // namespace attsim::cli
