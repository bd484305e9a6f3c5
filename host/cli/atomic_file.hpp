// atomic_file.hpp — an output file that appears complete or not at all.
//
// Writes go to a hidden temporary file in the target's directory, `.NAME.partial-XXXXXX` with a name of
// its own (created exclusively, so concurrent runs never share one); commit() flushes, closes and renames
// it into place (rename is atomic within a file system). If commit() is never reached — an error, an
// exception, an interrupt (interrupt.hpp) — the destructor removes the temporary, so no half-written
// file is ever left under the target's name. A new file gets the permissions a plain create would give
// it (0666 less the umask); a file replaced keeps its permission bits (not its owner, and other hard links
// to it keep the old contents). A symbolic link is followed: the file it points to is replaced, the link
// stays. A target that exists and is no regular file (a device such as /dev/null, a pipe) is written in
// place, as an ordinary open would: only a regular file can appear whole.
#pragma once

#include <cstdio>
#include <string>

namespace attsim::cli {

class AtomicFile {
 public:
  AtomicFile() = default;
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Creates the temporary for `target` (or opens a device or pipe there); false (with error() set) when
  /// that is impossible.
  bool open(const std::string& target);

  /// The stream to write to (valid between open() and commit()).
  std::FILE* stream() const noexcept { return f_; }

  /// Flushes, closes and renames into place; false (with error() set, temporary removed) on failure.
  bool commit();

  /// Why the last open() or commit() failed.
  const std::string& error() const noexcept { return error_; }

 private:
  void discard() noexcept;
  bool open_in_place(const std::string& path);

  std::FILE* f_ = nullptr;  //!< the stream being written
  std::string path_;        //!< the path as given (named in errors)
  std::string final_;       //!< the file written once links are followed
  std::string tmp_;         //!< the temporary (empty when writing in place)
  std::string error_;       //!< why the last call failed
};

}  // namespace attsim::cli
