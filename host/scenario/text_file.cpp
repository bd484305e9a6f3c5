// text_file.cpp — read_text_file.
#include "scenario/text_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace attsim::host {

TextFile read_text_file(const std::string& path, const char* kind) noexcept {
  TextFile f;
  try {
    const std::string what = std::string(" the ") + kind + " file";
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
      f.error = path + ": is a directory, not a " + kind + " file";
      return f;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      f.error = path + ": cannot open" + what;
      return f;
    }
    std::ostringstream buf;
    buf << in.rdbuf();
    if (in.bad()) {
      f.error = path + ": cannot read" + what;
      return f;
    }
    f.text = buf.str();
    f.ok = true;
  } catch (...) {
    f.text.clear();
    f.error = path + ": cannot read the " + kind + " file";
  }
  return f;
}

}  // namespace attsim::host
