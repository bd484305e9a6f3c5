// summary_table.hpp — the rows of summary.csv: one per run, in run order.
//
// Columns: index, status, the drawn values (named by their keys, dispersion.hpp), the metrics chosen
// (campaign_spec.hpp's order), detail (why a run is not ok; quoted). Numbers are printed with 17
// significant digits, so a value reads back to the same double and the same run prints the same bytes
// whichever worker, thread count or MPI layout computed it. settled is 1 or 0; settle_time_s is empty
// when the run did not settle, energy_drift where the Jacobi integral is not defined, and every metric
// when the run is not ok.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "campaign/campaign_spec.hpp"
#include "campaign/run.hpp"

namespace attsim::campaign {

class SummaryTable {
 public:
  SummaryTable(std::vector<std::string> drawn_columns, std::vector<Metric> metrics);

  /// The header line (no newline).
  const std::string& header() const { return header_; }

  /// The row of run `index` (no newline).
  std::string row(std::uint64_t index, const RunOutcome& out, const std::vector<double>& drawn) const;

 private:
  std::vector<std::string> drawn_columns_;
  std::vector<Metric> metrics_;
  std::string header_;
};

/// The index a row starts with, and whether its status is "ok"; false when the row is malformed.
bool parse_row_head(const std::string& row, std::uint64_t& index, bool& ok);

}  // namespace attsim::campaign
