// text_file.hpp — a whole input file (scenario, campaign) read into memory, with a message that names it.
#pragma once

#include <string>

namespace attsim::host {

/// What read_text_file produced: the file's bytes, or why there are none.
struct TextFile {
  bool ok = false;    //!< the whole file was read
  std::string text;   //!< its bytes (when ok)
  std::string error;  //!< "<path>: is a directory, not a <kind> file", "…: cannot open the <kind> file" or
                      //!< "…: cannot read the <kind> file" (when not ok)
};

/// Reads the file at path; kind names it in the error ("scenario", "campaign"). Never throws.
TextFile read_text_file(const std::string& path, const char* kind) noexcept;

}  // namespace attsim::host
