// summary_table.cpp — see summary_table.hpp.
#include "campaign/summary_table.hpp"

#include <cmath>
#include <cstdio>

namespace attsim::campaign {
namespace {

std::string number(double x) {
  if (!std::isfinite(x)) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' || c == '\r' ? ' ' : c);
  return q + "\"";
}

/// "index,status,<drawn columns>,<metrics>,detail".
std::string header_line(const std::vector<std::string>& drawn_columns, const std::vector<Metric>& metrics) {
  std::string h = "index,status";
  for (const std::string& c : drawn_columns) h += "," + c;
  for (Metric m : metrics) h += std::string(",") + metric_name(m);
  return h + ",detail";
}

}  // namespace

SummaryTable::SummaryTable(std::vector<std::string> drawn_columns, std::vector<Metric> metrics)
    : drawn_columns_(std::move(drawn_columns)), metrics_(std::move(metrics)),
      header_(header_line(drawn_columns_, metrics_)) {}

std::string SummaryTable::row(std::uint64_t index, const RunOutcome& out, const std::vector<double>& drawn) const {
  std::string r = std::to_string(index) + "," + run_status_name(out.status);
  for (double v : drawn) r += "," + number(v);
  const bool ok = out.status == RunStatus::ok;
  for (Metric m : metrics_) {
    r += ",";
    if (!ok) continue;
    const host::SettleMetrics& s = out.settle;
    switch (m) {
      case Metric::settled: r += s.settled ? "1" : "0"; break;
      case Metric::settle_time_s: r += s.settled ? number(s.settle_time_s) : ""; break;
      case Metric::final_angle_deg: r += number(s.final_angle_deg); break;
      case Metric::final_rotation_to_field_deg: r += number(s.final_rotation_to_field_deg); break;
      case Metric::max_angle_deg: r += number(s.max_angle_deg); break;
      case Metric::max_rate_rad_s: r += number(s.max_rate_rad_s); break;
      case Metric::energy_drift: r += out.energy_drift ? number(*out.energy_drift) : ""; break;
    }
  }
  r += "," + (out.detail.empty() ? std::string() : quoted(out.detail));
  return r;
}

bool parse_row_head(const std::string& row, std::uint64_t& index, bool& ok) {
  std::size_t i = 0;
  std::uint64_t v = 0;
  while (i < row.size() && row[i] >= '0' && row[i] <= '9' && i < 19) v = v * 10 + std::uint64_t(row[i++] - '0');
  if (i == 0 || i >= row.size() || row[i] != ',') return false;
  index = v;
  ok = row.compare(i + 1, 3, "ok,") == 0;
  return true;
}

}  // namespace attsim::campaign
