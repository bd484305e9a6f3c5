// atomic_file_test.cpp — what AtomicFile (host/cli/atomic_file.hpp) leaves at the target: a new file or a
// whole replacement, the replaced file's permissions, a symbolic link followed, a pipe written in place.
#include "cli/atomic_file.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "CppUTest/TestHarness.h"

namespace fs = std::filesystem;
using attsim::cli::AtomicFile;

namespace {

std::string read_all(const fs::path& p) {
  std::string text;
  if (std::FILE* f = std::fopen(p.c_str(), "rb")) {
    char buf[256];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f)) > 0;) text.append(buf, n);
    std::fclose(f);
  }
  return text;
}

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

/// Writes `text` through an AtomicFile opened at `path`; true when open and commit both succeed.
bool write_atomically(const fs::path& path, const std::string& text) {
  AtomicFile f;
  if (!f.open(path.string())) return false;
  std::fputs(text.c_str(), f.stream());
  return f.commit();
}

/// Entries of dir (to see that no temporary is left).
int entries(const fs::path& dir) {
  int n = 0;
  for (auto it = fs::directory_iterator(dir); it != fs::directory_iterator(); ++it) ++n;
  return n;
}

}  // namespace

TEST_GROUP(AtomicFile) {
  fs::path dir;
  void setup() override {
    dir = fs::temp_directory_path() / ("attsim_atomic_file_test_" + std::to_string(getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void teardown() override { fs::remove_all(dir); }
};

TEST(AtomicFile, AFileIsCreatedOnlyAtCommitAndAnUncommittedOneLeavesNothing) {
  {
    AtomicFile f;
    CHECK(f.open((dir / "out.csv").string()));
    std::fputs("partial", f.stream());
    CHECK(!fs::exists(dir / "out.csv"));
  }
  LONGS_EQUAL(0, entries(dir));
  CHECK(write_atomically(dir / "out.csv", "whole"));
  STRCMP_EQUAL("whole", read_all(dir / "out.csv").c_str());
  LONGS_EQUAL(1, entries(dir));
}

TEST(AtomicFile, AReplacedFileKeepsItsPermissionBits) {
  write_text(dir / "out.csv", "old");
  fs::permissions(dir / "out.csv", fs::perms::owner_read | fs::perms::owner_write);
  CHECK(write_atomically(dir / "out.csv", "new"));
  STRCMP_EQUAL("new", read_all(dir / "out.csv").c_str());
  CHECK(fs::status(dir / "out.csv").permissions() == (fs::perms::owner_read | fs::perms::owner_write));
}

TEST(AtomicFile, ASymbolicLinkStaysALinkAndTheFileItNamesIsReplaced) {
  fs::create_directories(dir / "data");
  write_text(dir / "data" / "target.csv", "old");
  fs::create_symlink("data/target.csv", dir / "link.csv");  // relative to the link's directory
  CHECK(write_atomically(dir / "link.csv", "new"));
  CHECK(fs::is_symlink(dir / "link.csv"));
  STRCMP_EQUAL("new", read_all(dir / "data" / "target.csv").c_str());
  LONGS_EQUAL(1, entries(dir / "data"));  // the temporary was made beside the target and is gone
}

TEST(AtomicFile, APipeIsWrittenInPlaceAndStaysAPipe) {
  const fs::path fifo = dir / "pipe";
  CHECK(::mkfifo(fifo.c_str(), 0600) == 0);
  // A reader that does not block: the writer's open then succeeds at once.
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  CHECK(reader >= 0);
  CHECK(write_atomically(fifo, "through the pipe"));
  char buf[64] = {};
  const ssize_t n = ::read(reader, buf, sizeof buf - 1);
  ::close(reader);
  CHECK(fs::is_fifo(fifo));
  STRCMP_EQUAL("through the pipe", std::string(buf, n > 0 ? static_cast<std::size_t>(n) : 0u).c_str());
}

TEST(AtomicFile, ADirectoryIsRefusedNamingThePath) {
  AtomicFile f;
  CHECK(!f.open(dir.string()));
  CHECK(f.error().find(dir.string()) != std::string::npos);
  CHECK(f.error().find("directory") != std::string::npos);
}
