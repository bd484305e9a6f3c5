// campaign_dir.cpp — see campaign_dir.hpp.
#include "campaign/campaign_dir.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <openssl/evp.h>

#include "campaign/summary_table.hpp"
#include "cli/atomic_file.hpp"
#include "cli/json_writer.hpp"

namespace attsim::campaign {
namespace fs = std::filesystem;

bool read_shards(const std::string& dir, const std::string& header, ShardContents& out, std::string& error) {
  out = ShardContents{};
  const fs::path shards = fs::path(dir) / "shards";
  std::error_code ec;
  if (!fs::is_directory(shards, ec)) return true;
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : fs::directory_iterator(shards, ec))
    if (e.path().extension() == ".csv") files.push_back(e.path());
  if (ec) {
    error = shards.string() + ": cannot list the shards (" + ec.message() + ")";
    return false;
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& p : files) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream buf;
    buf << in.rdbuf();
    if (!in && !in.eof()) {
      error = p.string() + ": cannot read the shard";
      return false;
    }
    const std::string text = buf.str();
    std::size_t pos = 0;
    bool first = true;
    while (pos < text.size()) {
      const std::size_t nl = text.find('\n', pos);
      if (nl == std::string::npos) break;  // cut short: the run is not recorded
      const std::string line = text.substr(pos, nl - pos);
      pos = nl + 1;
      if (first) {
        if (line != header) {
          error = p.string() + ": its columns differ from this campaign's (a shard of another campaign?)";
          return false;
        }
        first = false;
        continue;
      }
      std::uint64_t index = 0;
      bool ok = false;
      if (!parse_row_head(line, index, ok)) {
        error = p.string() + ": a malformed row";
        return false;
      }
      const auto [it, inserted] = out.rows.emplace(index, line);
      if (!inserted && it->second != line) {
        error = p.string() + ": run " + std::to_string(index) + " is recorded twice with different results";
        return false;
      }
      if (inserted && !ok) ++out.failed;
    }
  }
  return true;
}

Ranges done_ranges(const std::map<std::uint64_t, std::string>& rows) {
  Ranges r;
  for (const auto& [i, row] : rows) {
    if (!r.empty() && r.back().second == i) {
      ++r.back().second;
    } else {
      r.emplace_back(i, i + 1);
    }
  }
  return r;
}

ShardWriter::~ShardWriter() {
  if (f_) std::fclose(f_);
}

bool ShardWriter::open(const std::string& dir, const std::string& stem, const std::string& header, std::string& error) {
  const fs::path shards = fs::path(dir) / "shards";
  std::error_code ec;
  fs::create_directories(shards, ec);
  const fs::path p = shards / (stem + ".csv");
  f_ = std::fopen(p.c_str(), "wx");
  if (!f_) {
    error = p.string() + ": cannot create the shard (" + std::strerror(errno) + ")";
    return false;
  }
  return write(header);
}

bool ShardWriter::write(const std::string& row) {
  return f_ && std::fputs(row.c_str(), f_) >= 0 && std::fputc('\n', f_) != EOF && std::fflush(f_) == 0;
}

bool write_manifest(const std::string& dir, const Manifest& m, std::string& error) {
  cli::JsonObject j;
  j.add("campaign_file", m.campaign_file).add("campaign_sha256", m.campaign_sha256);
  j.add("scenario_file", m.scenario_file).add("scenario_sha256", m.scenario_sha256);
  j.add("attsim_version", m.version).add("git_revision", m.git_revision);
  j.add("seed", m.seed).add("runs", m.runs).add("duration_s", m.duration_s);
  std::vector<cli::JsonObject> disp;
  for (const auto& [key, column] : m.dispersions) {
    cli::JsonObject d;
    d.add("key", key).add("column", column);
    disp.push_back(d);
  }
  j.add("dispersions", disp);
  std::vector<cli::JsonObject> done;
  std::uint64_t recorded = 0;
  for (const auto& [a, b] : m.done) {
    cli::JsonObject d;
    d.add("first", a).add("end", b);
    done.push_back(d);
    recorded += b - a;
  }
  j.add("done", done).add("recorded", recorded).add("failed", m.failed).add("complete", recorded == m.runs);
  cli::AtomicFile f;
  const std::string path = (fs::path(dir) / "manifest.json").string();
  if (!f.open(path)) {
    error = f.error();
    return false;
  }
  std::fputs(j.str().c_str(), f.stream());
  std::fputc('\n', f.stream());
  if (!f.commit()) {
    error = f.error();
    return false;
  }
  return true;
}

namespace {

/// The character a JSON escape \c stands for (those cli::json_string writes but \u), or 0.
char json_unescaped(char c) {
  switch (c) {
    case '"': return '"';
    case '\\': return '\\';
    case 'n': return '\n';
    case 't': return '\t';
    case 'r': return '\r';
    default: return 0;
  }
}

/// The string value of "key": "…" in our own manifest's JSON, unescaped as cli::json_string escapes.
bool json_string_value(const std::string& text, const std::string& key, std::string& value) {
  const std::string pattern = "\"" + key + "\": \"";
  const std::size_t at = text.find(pattern);
  if (at == std::string::npos) return false;
  value.clear();
  for (std::size_t i = at + pattern.size(); i < text.size(); ++i) {
    if (text[i] == '"') return true;
    if (text[i] != '\\' || i + 1 >= text.size()) {
      value += text[i];
    } else if (text[i + 1] == 'u' && i + 5 < text.size()) {  // \u00XX: a control character
      value += static_cast<char>(std::strtol(text.substr(i + 2, 4).c_str(), nullptr, 16));
      i += 5;
    } else if (const char c = json_unescaped(text[i + 1])) {
      value += c;
      ++i;
    } else {
      return false;
    }
  }
  return false;
}

}  // namespace

bool read_manifest_identity(const std::string& dir, Manifest& recorded, std::string& error) {
  const fs::path p = fs::path(dir) / "manifest.json";
  std::error_code ec;
  if (!fs::exists(p, ec)) return false;
  std::ifstream in(p, std::ios::binary);
  std::ostringstream buf;
  buf << in.rdbuf();
  const std::string text = buf.str();
  if (!json_string_value(text, "campaign_file", recorded.campaign_file) ||
      !json_string_value(text, "campaign_sha256", recorded.campaign_sha256) ||
      !json_string_value(text, "scenario_file", recorded.scenario_file) ||
      !json_string_value(text, "scenario_sha256", recorded.scenario_sha256)) {
    error = p.string() + ": not a campaign manifest (no campaign_file, scenario_file and their SHA-256)";
    return false;
  }
  return true;
}

bool write_summary(const std::string& dir, const std::string& header, const ShardContents& c, std::string& error) {
  cli::AtomicFile f;
  if (!f.open((fs::path(dir) / "summary.csv").string())) {
    error = f.error();
    return false;
  }
  std::fputs(header.c_str(), f.stream());
  std::fputc('\n', f.stream());
  for (const auto& [i, row] : c.rows) {
    std::fputs(row.c_str(), f.stream());
    std::fputc('\n', f.stream());
  }
  if (!f.commit()) {
    error = f.error();
    return false;
  }
  return true;
}

std::string sha256_hex(const std::string& bytes) {
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), md, &len, EVP_sha256(), nullptr) != 1) return "";
  static const char hex[] = "0123456789abcdef";
  std::string s;
  for (unsigned int i = 0; i < len; ++i) {
    s += hex[md[i] >> 4];
    s += hex[md[i] & 0xf];
  }
  return s;
}

}  // namespace attsim::campaign
