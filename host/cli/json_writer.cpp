// json_writer.cpp — see json_writer.hpp.
#include "cli/json_writer.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

namespace attsim::cli {
std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string json_string(const std::string& s) {
  std::string o = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': o += "\\\""; break;
      case '\\': o += "\\\\"; break;
      case '\n': o += "\\n"; break;
      case '\t': o += "\\t"; break;
      case '\r': o += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
          o += buf;
        } else {
          o += c;
        }
    }
  }
  return o + "\"";
}

JsonObject& JsonObject::scalar(const std::string& key, std::string text) {
  Entry e;
  e.key = key;
  e.text = std::move(text);
  entries_.push_back(std::move(e));
  return *this;
}

JsonObject& JsonObject::add(const std::string& key, double value) { return scalar(key, json_number(value)); }
JsonObject& JsonObject::add(const std::string& key, const std::optional<double>& value) {
  return scalar(key, value ? json_number(*value) : "null");
}
JsonObject& JsonObject::add(const std::string& key, std::uint64_t value) { return scalar(key, std::to_string(value)); }
JsonObject& JsonObject::add(const std::string& key, bool value) { return scalar(key, value ? "true" : "false"); }
JsonObject& JsonObject::add(const std::string& key, const std::string& value) { return scalar(key, json_string(value)); }
JsonObject& JsonObject::add(const std::string& key, const char* value) { return add(key, std::string(value)); }
JsonObject& JsonObject::add(const std::string& key, const std::vector<double>& values) {
  std::string s = "[";
  for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + json_number(values[i]);
  return scalar(key, s + "]");
}
JsonObject& JsonObject::add(const std::string& key, const JsonObject& value) {
  Entry e;
  e.kind = Entry::Kind::object;
  e.key = key;
  e.objects.push_back(value);
  entries_.push_back(std::move(e));
  return *this;
}
JsonObject& JsonObject::add(const std::string& key, const std::vector<JsonObject>& values) {
  Entry e;
  e.kind = Entry::Kind::array;
  e.key = key;
  e.objects = values;
  entries_.push_back(std::move(e));
  return *this;
}

std::string JsonObject::str(int indent) const { return render(indent, 0) + "\n"; }

std::string JsonObject::render(int indent, int level) const {
  const auto pad = [indent](int l) { return std::string(static_cast<std::size_t>(indent * l), ' '); };
  std::string o = "{";
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = entries_[i];
    o += (i ? ",\n" : "\n") + pad(level + 1) + json_string(e.key) + ": ";
    switch (e.kind) {
      case Entry::Kind::scalar: o += e.text; break;
      case Entry::Kind::object: o += e.objects.front().render(indent, level + 1); break;
      case Entry::Kind::array:
        o += "[";
        for (std::size_t k = 0; k < e.objects.size(); ++k) {
          o += (k ? ",\n" : "\n") + pad(level + 2) + e.objects[k].render(indent, level + 2);
        }
        o += e.objects.empty() ? "]" : "\n" + pad(level + 1) + "]";
        break;
    }
  }
  return o + (entries_.empty() ? "}" : "\n" + pad(level) + "}");
}

}  // namespace attsim::cli
