// json_writer.hpp — a small JSON object builder for the verbs' --json output.
//
// Values are rendered when added: numbers with 17 significant digits (non-finite ones as null, which
// JSON cannot otherwise express), strings escaped. Keys keep the order they were added in.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace attsim::cli {

class JsonObject {
 public:
  JsonObject& add(const std::string& key, double value);
  JsonObject& add(const std::string& key, const std::optional<double>& value);  //!< null when empty
  JsonObject& add(const std::string& key, std::uint64_t value);
  JsonObject& add(const std::string& key, bool value);
  JsonObject& add(const std::string& key, const std::string& value);
  JsonObject& add(const std::string& key, const char* value);
  JsonObject& add(const std::string& key, const std::vector<double>& values);
  JsonObject& add(const std::string& key, const JsonObject& value);
  JsonObject& add(const std::string& key, const std::vector<JsonObject>& values);

  /// The object as JSON text, indented by `indent` spaces per level.
  std::string str(int indent = 2) const;

 private:
  /// One member: a rendered scalar (or array of numbers), a nested object, or an array of objects.
  struct Entry {
    enum class Kind { scalar, object, array } kind = Kind::scalar;
    std::string key;                  //!< member name
    std::string text;                 //!< rendered value when scalar
    std::vector<JsonObject> objects;  //!< the object (one) or the array's objects
  };

  JsonObject& scalar(const std::string& key, std::string text);
  std::string render(int indent, int level) const;

  std::vector<Entry> entries_;  //!< members in insertion order
};

/// A JSON number (17 significant digits) or null when x is not finite.
std::string json_number(double x);

/// A JSON string literal.
std::string json_string(const std::string& s);

}  // namespace attsim::cli
