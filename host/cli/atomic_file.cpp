// atomic_file.cpp — see atomic_file.hpp.
#include "cli/atomic_file.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace attsim::cli {

AtomicFile::~AtomicFile() { discard(); }

bool AtomicFile::open(const std::string& path) {
  discard();
  path_ = path;
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  if (base.empty()) {
    error_ = path + ": not a file name";
    return false;
  }
  std::string templ = dir + "." + base + ".partial-XXXXXX";
  std::vector<char> buf(templ.begin(), templ.end());
  buf.push_back('\0');
  const int fd = mkstemp(buf.data());
  if (fd < 0) {
    error_ = path + ": cannot create a file there (" + std::strerror(errno) + ")";
    return false;
  }
  tmp_ = buf.data();
  const mode_t mask = umask(0);  // mkstemp makes the file 0600; give it the usual 0666 & ~umask
  umask(mask);
  fchmod(fd, 0666 & ~mask);
  f_ = fdopen(fd, "w");
  if (!f_) {
    error_ = path + ": " + std::strerror(errno);
    ::close(fd);
    std::remove(tmp_.c_str());
    tmp_.clear();
    return false;
  }
  return true;
}

bool AtomicFile::commit() {
  if (!f_) {
    error_ = path_ + ": not open";
    return false;
  }
  const bool written = std::fflush(f_) == 0 && !std::ferror(f_);
  const bool closed = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!written || !closed) {
    error_ = path_ + ": write failed (" + std::strerror(errno) + ")";
    discard();
    return false;
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    error_ = path_ + ": cannot move the finished file into place (" + std::strerror(errno) + ")";
    discard();
    return false;
  }
  tmp_.clear();
  return true;
}

void AtomicFile::discard() noexcept {
  if (f_) {
    std::fclose(f_);
    f_ = nullptr;
  }
  if (!tmp_.empty()) {
    std::remove(tmp_.c_str());
    tmp_.clear();
  }
}

}  // namespace attsim::cli
