// output_files.hpp — the verbs' result files (CSV, PNG) in an output directory, each written whole.
#pragma once

#include <cstdio>
#include <functional>
#include <string>

namespace attsim::cli {

/// Creates `dir` (and parents) or fails the verb naming it.
void make_output_dir_or_fail(const std::string& verb, const std::string& dir);

/// Writes `path` through an AtomicFile with `body` (which gets the stream); fails the verb on error or
/// when a signal asked to stop (interrupt.hpp), leaving no file under that name.
void write_file_or_fail(const std::string& verb, const std::string& path, const std::function<void(std::FILE*)>& body);

}  // namespace attsim::cli
