#include "core/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

namespace mmc {
namespace {

std::string type_name(const nlohmann::json& v) {
  if (v.is_number_integer()) return "an integer";
  if (v.is_number()) return "a number";
  if (v.is_string()) return "a string";
  if (v.is_boolean()) return "a boolean";
  if (v.is_array()) return "an array";
  if (v.is_object()) return "an object";
  return "null";
}

// JSON pointer escaping of one reference token (RFC 6901).
std::string escape_token(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

std::string quoted_list(std::initializer_list<std::string_view> keys) {
  std::string out;
  for (std::string_view k : keys) {
    if (!out.empty()) out += ", ";
    out += '"';
    out += k;
    out += '"';
  }
  return out;
}

}  // namespace

JsonReader::JsonReader(const nlohmann::json& value, std::string source, std::string path)
    : value_(&value), source_(std::move(source)), path_(std::move(path)) {}

std::string JsonReader::where() const { return source_ + ": " + (path_.empty() ? "/" : path_); }

void JsonReader::fail(std::string_view what) const { throw UserError(where() + ": " + std::string(what)); }

void JsonReader::expect_keys(std::initializer_list<std::string_view> required,
                             std::initializer_list<std::string_view> optional) const {
  if (!value_->is_object()) fail("expected an object, found " + type_name(*value_));
  for (std::string_view key : required) {
    if (!value_->contains(key)) fail("missing required key \"" + std::string(key) + "\"");
  }
  for (const auto& [key, unused] : value_->items()) {
    const auto known = [&](std::string_view k) { return k == key; };
    if (std::none_of(required.begin(), required.end(), known) &&
        std::none_of(optional.begin(), optional.end(), known)) {
      std::string allowed = quoted_list(required);
      if (optional.size() > 0) allowed += (allowed.empty() ? "" : ", ") + quoted_list(optional);
      fail("unknown key \"" + key + "\" (allowed: " + allowed + ")");
    }
  }
}

bool JsonReader::has(std::string_view key) const {
  return value_->is_object() && value_->contains(key);
}

JsonReader JsonReader::at(std::string_view key) const {
  if (!value_->is_object()) fail("expected an object, found " + type_name(*value_));
  const auto it = value_->find(key);
  if (it == value_->end()) fail("missing required key \"" + std::string(key) + "\"");
  return JsonReader(*it, source_, path_ + "/" + escape_token(key));
}

std::optional<JsonReader> JsonReader::find(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return at(key);
}

std::vector<JsonReader> JsonReader::elements() const {
  if (!value_->is_array()) fail("expected an array, found " + type_name(*value_));
  std::vector<JsonReader> out;
  out.reserve(value_->size());
  for (std::size_t i = 0; i < value_->size(); ++i) {
    out.emplace_back((*value_)[i], source_, path_ + "/" + std::to_string(i));
  }
  return out;
}

double JsonReader::number() const {
  if (!value_->is_number()) fail("expected a number, found " + type_name(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}

double JsonReader::positive_number() const {
  const double v = number();
  if (!(v > 0.0)) fail("expected a positive number, found " + value_->dump());
  return v;
}

double JsonReader::number_in(double min, double max, std::string_view unit) const {
  const double v = number();
  if (!(v >= min && v <= max)) {
    const auto text = [](double x) {
      std::ostringstream s;
      s << x;
      return s.str();
    };
    const std::string u = unit.empty() ? "" : " " + std::string(unit);
    fail("expected a number from " + text(min) + " to " + text(max) + u + ", found " + text(v));
  }
  return v;
}

double JsonReader::non_negative_number() const {
  const double v = number();
  if (v < 0.0) fail("expected a number >= 0, found " + value_->dump());
  return v;
}

std::int64_t JsonReader::integer() const {
  if (value_->is_number_float()) {
    const double v = value_->get<double>();
    if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 9e15) return static_cast<std::int64_t>(v);
    fail("expected an integer, found " + value_->dump());
  }
  if (value_->is_number_unsigned() &&
      value_->get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
    fail("integer out of range: " + value_->dump());
  }
  if (!value_->is_number_integer()) fail("expected an integer, found " + type_name(*value_));
  return value_->get<std::int64_t>();
}

int JsonReader::int32() const {
  const std::int64_t v = integer();
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
    fail("integer out of range: " + value_->dump());
  }
  return static_cast<int>(v);
}

std::int64_t JsonReader::count() const {
  const std::int64_t v = integer();
  if (v < 0) fail("a count must not be negative");
  return v;
}

bool JsonReader::boolean() const {
  if (!value_->is_boolean()) fail("expected true or false, found " + type_name(*value_));
  return value_->get<bool>();
}

std::string JsonReader::string() const {
  if (!value_->is_string()) fail("expected a string, found " + type_name(*value_));
  return value_->get<std::string>();
}

void read_optional_positive(const JsonReader& in, std::string_view key, double& value) {
  if (const auto v = in.find(key)) value = v->positive_number();
}

void read_optional_non_negative(const JsonReader& in, std::string_view key, double& value) {
  if (const auto v = in.find(key)) value = v->non_negative_number();
}

void read_optional_int(const JsonReader& in, std::string_view key, int& value, int min, int max) {
  const auto v = in.find(key);
  if (!v) return;
  const int read = v->int32();
  if (read < min || read > max) {
    v->fail("expected an integer from " + std::to_string(min) + " to " + std::to_string(max) + ", found " +
            std::to_string(read));
  }
  value = read;
}

void read_optional_range(const JsonReader& in, std::string_view key, double& value, double min, double max,
                         std::string_view unit) {
  if (const auto v = in.find(key)) value = v->number_in(min, max, unit);
}

void read_optional_bool(const JsonReader& in, std::string_view key, bool& value) {
  if (const auto v = in.find(key)) value = v->boolean();
}

nlohmann::json read_json_file(const std::filesystem::path& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw UserError(path.string() + ": is a directory, not a JSON file");
  std::ifstream in(path);
  if (!in) {
    throw UserError(path.string() + ": cannot open (" + std::generic_category().message(errno) + ")");
  }
  // JSON allows an object to repeat a key and nlohmann keeps the last; a file that says two
  // things is refused instead.
  std::vector<std::set<std::string>> keys;  // of each open object
  const auto no_duplicates = [&](int, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if (event == Event::object_start) keys.emplace_back();
    if (event == Event::object_end && !keys.empty()) keys.pop_back();
    if (event == Event::key && !keys.empty() && !keys.back().insert(parsed.get<std::string>()).second) {
      throw UserError(path.string() + ": invalid JSON: the key \"" + parsed.get<std::string>() +
                      "\" appears twice in one object");
    }
    return true;
  };
  try {
    return nlohmann::json::parse(in, no_duplicates);
  } catch (const nlohmann::json::exception& e) {  // syntax errors and number overflow
    // nlohmann's message starts with "[json.exception.parse_error.101] parse error at line..."
    std::string what = e.what();
    const auto pos = what.find("] ");
    if (pos != std::string::npos) what = what.substr(pos + 2);
    throw UserError(path.string() + ": invalid JSON: " + what);
  }
}

void write_text_file(const std::filesystem::path& path, std::string_view text) {
  if (path.empty()) throw UserError("an output file needs a name, not \"\"");
  std::error_code kind;
  if (std::filesystem::is_directory(path, kind)) throw UserError(path.string() + ": is a directory, not a file to write");
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw UserError(path.string() + ": cannot write (" + std::generic_category().message(errno) + ")");
    }
    out << text;
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw UserError(path.string() + ": write failed");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw UserError(path.string() + ": cannot replace (" + ec.message() + ")");
  }
}

void write_json_file(const std::filesystem::path& path, const nlohmann::json& value) {
  write_text_file(path, value.dump(2) + "\n");
}

}  // namespace mmc
