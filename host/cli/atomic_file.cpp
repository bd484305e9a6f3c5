// atomic_file.cpp — see atomic_file.hpp.
#include "cli/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>

#include <fcntl.h>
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

}  // namespace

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
    error_ = path + ": cannot create a file there (" + std::strerror(errno) + ")";
    tmp_.clear();
    return false;
  }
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
