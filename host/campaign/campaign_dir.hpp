// campaign_dir.hpp — a campaign's output directory: shard files, summary.csv, manifest.json.
//
//   DIR/shards/<host>-<pid>-<worker>.csv   one per worker and invocation: the header, then one row per
//                                          finished run, flushed as each run ends (a killed process
//                                          loses at most the run in flight)
//   DIR/summary.csv                        every run recorded in any shard, in run order (merge_shards)
//   DIR/manifest.json                      what the campaign is (hashes of the campaign file and the
//                                          base scenario, version, revision, seed, runs) and which runs
//                                          are done, as half-open ranges [a, b)
// Every whole file is written through an AtomicFile; shards are append-only.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace attsim::campaign {

/// Half-open ranges [a, b) of run indices.
using Ranges = std::vector<std::pair<std::uint64_t, std::uint64_t>>;

/// The recorded rows by run index.
struct ShardContents {
  std::map<std::uint64_t, std::string> rows;  //!< index → row (no newline)
  std::uint64_t failed = 0;                   //!< rows whose status is not ok
};

/// Reads every shard in dir/shards; false (error set) when a shard's header differs from `header` or
/// two shards disagree on a run. A last line without its newline (a write cut short) is ignored.
bool read_shards(const std::string& dir, const std::string& header, ShardContents& out, std::string& error);

/// The runs present in `rows`, as ranges.
Ranges done_ranges(const std::map<std::uint64_t, std::string>& rows);

/// One worker's shard: created with the header, appended row by row.
class ShardWriter {
 public:
  ShardWriter() = default;
  ~ShardWriter();
  ShardWriter(const ShardWriter&) = delete;
  ShardWriter& operator=(const ShardWriter&) = delete;

  /// Creates dir/shards/<stem>.csv with the header; false (error set) on failure.
  bool open(const std::string& dir, const std::string& stem, const std::string& header, std::string& error);

  /// Appends one row and flushes it to the kernel; false on failure.
  bool write(const std::string& row);

 private:
  std::FILE* f_ = nullptr;
};

/// What manifest.json records.
struct Manifest {
  std::string campaign_file, campaign_sha256;  //!< the campaign file and the SHA-256 of its bytes
  std::string scenario_file, scenario_sha256;  //!< the base scenario and the SHA-256 of its bytes
  std::string version, git_revision;           //!< of the attsim that wrote it
  std::uint64_t seed = 0, runs = 0;
  double duration_s = 0.0;                     //!< the base scenario's run.duration (plots censor there)
  std::vector<std::pair<std::string, std::string>> dispersions;  //!< (key, column to plot against)
  Ranges done;                                 //!< runs recorded
  std::uint64_t failed = 0;                    //!< recorded runs whose status is not ok
};

/// Writes dir/manifest.json whole; false (error set) on failure.
bool write_manifest(const std::string& dir, const Manifest& m, std::string& error);

/// What dir/manifest.json says the campaign is: its two files and their hashes, set in `recorded`;
/// false when there is none (error empty) or it is unreadable (error set).
bool read_manifest_identity(const std::string& dir, Manifest& recorded, std::string& error);

/// Writes dir/summary.csv whole: the header, then the rows in run order.
bool write_summary(const std::string& dir, const std::string& header, const ShardContents& c, std::string& error);

/// The SHA-256 of `bytes`, as 64 lowercase hex digits (what sha256sum prints for the file).
std::string sha256_hex(const std::string& bytes);

}  // namespace attsim::campaign
