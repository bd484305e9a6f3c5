// text_file_test.cpp — read_text_file: a file's exact bytes, and a message naming the path and the kind
// of file for a directory and a missing file.
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "scenario/text_file.hpp"

#include "CppUTest/TestHarness.h"

using attsim::host::read_text_file;
using attsim::host::TextFile;

namespace fs = std::filesystem;

TEST_GROUP(TextFile) {
  fs::path dir;
  void setup() override {
    dir = fs::temp_directory_path() / ("attsim_text_file_test_" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  void teardown() override {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

TEST(TextFile, ReadsEveryByteOfTheFileIncludingNulAndCarriageReturns) {
  static const char raw[] = "a = 1\r\nb = \"x\0y\"\n";
  const std::string bytes(raw, sizeof raw - 1);
  const fs::path p = dir / "s.toml";
  std::ofstream(p, std::ios::binary) << bytes;
  const TextFile f = read_text_file(p.string(), "scenario");
  CHECK_TRUE(f.ok);
  CHECK_EQUAL(bytes.size(), f.text.size());
  CHECK_TRUE(f.text == bytes);
  CHECK_TRUE(f.error.empty());
}

TEST(TextFile, ADirectoryIsRefusedByNameAndKind) {
  const TextFile f = read_text_file(dir.string(), "campaign");
  CHECK_FALSE(f.ok);
  STRCMP_EQUAL((dir.string() + ": is a directory, not a campaign file").c_str(), f.error.c_str());
}

TEST(TextFile, AMissingFileCannotBeOpened) {
  const std::string p = (dir / "missing.toml").string();
  const TextFile f = read_text_file(p, "scenario");
  CHECK_FALSE(f.ok);
  STRCMP_EQUAL((p + ": cannot open the scenario file").c_str(), f.error.c_str());
  CHECK_TRUE(f.text.empty());
}
