// atomic_file.cpp — see atomic_file.hpp.
#include "cli/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace attsim::cli {
namespace {

/// Attempts at a fresh temporary name before giving up (each fails only if the name exists).
constexpr int kNameAttempts = 100;

/// splitmix64: spreads a counter over 64 bits, so that successive names differ in every character.
std::uint64_t mix(std::uint64_t x) noexcept {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// Six characters from [A-Za-z0-9], different for every call in this process and likely across
/// processes (the process id and the clock are mixed in; a clash is retried by the caller).
std::string unique_suffix() {
  static std::atomic<std::uint64_t> counter{0};
  const auto now = static_cast<std::uint64_t>(std::chrono::steady_clock::now().time_since_epoch().count());
  std::uint64_t x = mix(now ^ (static_cast<std::uint64_t>(getpid()) << 40) ^ mix(counter.fetch_add(1)));
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
  std::string s(6, 'x');
  for (char& c : s) {
    c = kAlphabet[x % 62];
    x /= 62;
  }
  return s;
}

/// The file that `path` names once its symbolic links are followed (at most kLinkHops of them; a
/// relative link is taken from the link's own directory). A path that is no link is returned as is.
std::string follow_links(const std::string& path) {
  constexpr int kLinkHops = 40;  // as the kernel's own limit (ELOOP)
  std::string p = path;
  for (int hop = 0; hop < kLinkHops; ++hop) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    char target[4096];
    const ssize_t n = ::readlink(p.c_str(), target, sizeof target - 1);
    if (n < 0) return p;
    const std::string t(target, static_cast<std::size_t>(n));
    const std::size_t slash = p.find_last_of('/');
    if ((!t.empty() && t.front() == '/') || slash == std::string::npos) {
      p = t;
    } else {
      p.resize(slash + 1);
      p += t;
    }
  }
  return p;
}

}  // namespace

AtomicFile::~AtomicFile() { discard(); }

bool AtomicFile::open(const std::string& target) {
  discard();
  path_ = target;
  const std::string path = follow_links(target);
  struct stat existing {};
  const bool exists = ::stat(path.c_str(), &existing) == 0;
  if (exists && S_ISDIR(existing.st_mode)) {
    error_ = target + ": is a directory";
    return false;
  }
  if (exists && !S_ISREG(existing.st_mode)) return open_in_place(path);
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  if (base.empty()) {
    error_ = target + ": not a file name";
    return false;
  }
  // O_EXCL makes the name this call's alone; mode 0666 gets the process's umask from the kernel, so
  // the file ends with the permissions an ordinary create would give it, set on the file itself.
  int fd = -1;
  for (int attempt = 0; attempt < kNameAttempts && fd < 0; ++attempt) {
    tmp_ = dir;
    tmp_.append(".").append(base).append(".partial-").append(unique_suffix());
    fd = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    error_ = target + ": cannot create a file there (" + std::strerror(errno) + ")";
    tmp_.clear();
    return false;
  }
  // A file replaced keeps its permission bits (set on the descriptor, so on this file only).
  if (exists && ::fchmod(fd, existing.st_mode & 07777) != 0) {
    error_ = target + ": cannot give the new file the old one's permissions (" + std::strerror(errno) + ")";
    ::close(fd);
    std::remove(tmp_.c_str());
    tmp_.clear();
    return false;
  }
  f_ = fdopen(fd, "w");
  if (!f_) {
    error_ = target + ": " + std::strerror(errno);
    ::close(fd);
    std::remove(tmp_.c_str());
    tmp_.clear();
    return false;
  }
  final_ = path;
  return true;
}

bool AtomicFile::open_in_place(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0 || !(f_ = fdopen(fd, "w"))) {
    error_ = path_ + ": cannot write there (" + std::strerror(errno) + ")";
    if (fd >= 0) ::close(fd);
    return false;
  }
  final_ = path;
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
  if (tmp_.empty()) return true;  // written in place (a device or a pipe)
  if (std::rename(tmp_.c_str(), final_.c_str()) != 0) {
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
