// replay_main.cpp — runs a fuzz target's LLVMFuzzerTestOneInput over files, without libFuzzer.
//
// Linked into the `_replay` executables of every ordinary build (gcc or clang, with or without
// sanitizers), so the seed corpus and every input a fuzzing run once found stay regression tests.
// Usage: <target>_replay PATH...   (a directory means every regular file in it, in sorted order)
// Exit status 0 when every input ran (a failing input aborts the process); 1 when a path is
// unreadable or no input was found.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

/// Runs one file through the target; false when it cannot be read.
bool replay_file(const std::filesystem::path& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  const std::vector<char> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t ran = 0;
  for (int i = 1; i < argc; ++i) {
    const std::filesystem::path arg(argv[i]);
    std::error_code ec;
    std::vector<std::filesystem::path> files;
    if (std::filesystem::is_directory(arg, ec)) {
      for (const auto& entry : std::filesystem::directory_iterator(arg, ec))
        if (entry.is_regular_file()) files.push_back(entry.path());
      std::sort(files.begin(), files.end());
    } else {
      files.push_back(arg);
    }
    if (ec) {
      std::fprintf(stderr, "replay: cannot read '%s': %s\n", argv[i], ec.message().c_str());
      return 1;
    }
    for (const auto& file : files) {
      if (!replay_file(file)) {
        std::fprintf(stderr, "replay: cannot read '%s'\n", file.c_str());
        return 1;
      }
      ++ran;
    }
  }
  if (ran == 0) {
    std::fprintf(stderr, "replay: no input given (usage: %s PATH...)\n", argc > 0 ? argv[0] : "replay");
    return 1;
  }
  std::printf("replay: %zu inputs ran without a failure\n", ran);
  return 0;
}
