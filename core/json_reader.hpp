#pragma once
// Strict reading of JSON documents: every error names the source, the JSON path and what is
// wrong, and objects reject keys nobody expects. Every module's JSON input goes through here.
//
//   JsonReader root(doc, "target.json");
//   root.expect_keys({"cubes"}, {"name"});
//   for (const JsonReader& cube : root.at("cubes").elements()) { ... cube.at("x").integer() ... }
//
// Failures throw mmc::UserError, for example
//   target.json: /cubes/2/type: unknown cube type "green" (expected "red" or "blue")

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/error.hpp"

namespace mmc {

class JsonReader {
 public:
  /// `value` must outlive the reader and everything read from it.
  JsonReader(const nlohmann::json& value, std::string source, std::string path = "");

  const nlohmann::json& json() const { return *value_; }
  /// "source: /json/path", the prefix of every message.
  std::string where() const;
  [[noreturn]] void fail(std::string_view what) const;

  /// Requires an object holding every key of `required` and no key outside `required` and
  /// `optional`.
  void expect_keys(std::initializer_list<std::string_view> required,
                   std::initializer_list<std::string_view> optional = {}) const;
  bool has(std::string_view key) const;
  /// A member of an object, which must be present.
  JsonReader at(std::string_view key) const;
  /// A member of an object, if present.
  std::optional<JsonReader> find(std::string_view key) const;
  /// The elements of an array.
  std::vector<JsonReader> elements() const;

  double number() const;           // finite
  double positive_number() const;  // finite and > 0
  double non_negative_number() const;
  /// A number within [min, max]; the error names the range and, when given, its unit.
  double number_in(double min, double max, std::string_view unit = "") const;
  std::int64_t integer() const;
  int int32() const;
  std::int64_t count() const;  // an integer >= 0
  bool boolean() const;
  std::string string() const;

 private:
  const nlohmann::json* value_;
  std::string source_;
  std::string path_;
};

/// Optional members of parameter objects: when `key` is present its value replaces `value`
/// (checked as the name says), otherwise the default in `value` stays.
void read_optional_positive(const JsonReader& in, std::string_view key, double& value);
void read_optional_non_negative(const JsonReader& in, std::string_view key, double& value);
void read_optional_int(const JsonReader& in, std::string_view key, int& value, int min, int max);
/// A number within [min, max]; the error names the range and, when given, its unit.
void read_optional_range(const JsonReader& in, std::string_view key, double& value, double min, double max,
                         std::string_view unit = "");
void read_optional_bool(const JsonReader& in, std::string_view key, bool& value);

/// Parses a JSON file; a missing file or a syntax error is a UserError naming the file.
nlohmann::json read_json_file(const std::filesystem::path& path);
/// Writes `value` (indented) to `path` through a temporary file in the same folder and a
/// rename, so a failed write never leaves a half-written file behind.
void write_json_file(const std::filesystem::path& path, const nlohmann::json& value);
/// Writes text the same way.
void write_text_file(const std::filesystem::path& path, std::string_view text);

}  // namespace mmc
