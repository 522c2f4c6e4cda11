#include "core/file_format.hpp"

#include <charconv>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/json_reader.hpp"

namespace mmc {

const std::vector<FileFormat>& all_file_formats() {
  static const std::vector<FileFormat> all = {
      formats::kTarget,      formats::kConfiguration,     formats::kMotions,     formats::kPlan,
      formats::kLocalPlan,   formats::kSimParams,         formats::kLocalOptions, formats::kLab,
      formats::kVision,      formats::kTagTable,          formats::kCameraSetup, formats::kCameraCalibration,
      formats::kCoils,       formats::kCoilCalibration,   formats::kTraces,      formats::kResult,
      formats::kProvenance};
  return all;
}

std::string format_tag(FileFormat format) { return std::string(format.kind) + "/" + std::to_string(format.version); }

std::optional<std::pair<std::string, int>> stated_format(const JsonReader& in) {
  if (!in.has("format")) return std::nullopt;
  const std::string text = in.at("format").string();
  const std::size_t slash = text.rfind('/');
  int version = 0;
  const char* end = text.data() + text.size();
  const bool parsed = slash != std::string::npos && slash > 0 &&
                      std::from_chars(text.data() + slash + 1, end, version).ptr == end && version >= 1;
  if (!parsed) in.at("format").fail("\"" + text + "\" is not KIND/VERSION, e.g. \"configuration/1\"");
  return std::pair{text.substr(0, slash), version};
}

void check_format(const JsonReader& in, std::initializer_list<FileFormat> accepted) {
  const auto stated = stated_format(in);
  if (!stated) return;
  const auto& [kind, version] = *stated;
  std::string expected;
  for (const FileFormat& f : accepted) {
    if (f.kind != kind) {
      expected += (expected.empty() ? "" : " or ") + std::string(f.kind);
      continue;
    }
    if (version > f.version) {
      in.at("format").fail("\"" + kind + "/" + std::to_string(version) + "\" is newer than this mmc reads (" +
                           format_tag(f) + "); use the mmc that wrote it, or a newer one");
    }
    return;
  }
  in.at("format").fail("this is a " + kind + " file, expected " + expected);
}

nlohmann::json read_json_document(const std::filesystem::path& path, std::initializer_list<FileFormat> accepted) {
  nlohmann::json doc = read_json_file(path);
  check_format(JsonReader(doc, path.string()), accepted);
  if (doc.is_object()) doc.erase("format");
  return doc;
}

nlohmann::json with_format(nlohmann::json value, FileFormat format) {
  value["format"] = format_tag(format);
  return value;
}

void write_json_document(const std::filesystem::path& path, FileFormat format, const nlohmann::json& value) {
  write_json_file(path, with_format(value, format));
}

}  // namespace mmc
