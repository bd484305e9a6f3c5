// output_files.cpp — see output_files.hpp.
#include "cli/output_files.hpp"

#include <filesystem>
#include <system_error>

#include "cli/atomic_file.hpp"
#include "cli/cli_support.hpp"
#include "cli/interrupt.hpp"

namespace attsim::cli {

void make_output_dir_or_fail(const std::string& verb, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir, ec)) {
    fail(verb, dir + ": cannot create the output directory" + (ec ? " (" + ec.message() + ")" : std::string()));
  }
}

void write_file_or_fail(const std::string& verb, const std::string& path, const std::function<void(std::FILE*)>& body) {
  AtomicFile f;
  if (!f.open(path)) fail(verb, f.error());
  body(f.stream());
  fail_if_interrupted(verb);  // the temporary is removed as fail() unwinds
  if (!f.commit()) fail(verb, f.error());
}

}  // namespace attsim::cli
