#pragma once
// Which kind of file a JSON document is, and which version of its format (docs/formats.md,
// "Format versions").
//
// Every JSON file mmc writes starts with "format": "KIND/VERSION", e.g. "configuration/1". A
// reader accepts a file without it (files written before it existed), refuses one of another
// kind ("this is a plan file, not a configuration"), and refuses a newer version than it knows
// with a message that says so, instead of tripping over a key it has never seen.

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace mmc {

class JsonReader;

/// A kind of file and the newest version of its format this build reads (and the one it writes).
struct FileFormat {
  std::string_view kind;
  int version = 1;
  bool operator==(const FileFormat&) const = default;
};

namespace formats {
inline constexpr FileFormat kTarget{"target", 1};
inline constexpr FileFormat kConfiguration{"configuration", 1};
inline constexpr FileFormat kMotions{"motions", 1};
inline constexpr FileFormat kPlan{"plan", 1};
inline constexpr FileFormat kLocalPlan{"local-plan", 1};
inline constexpr FileFormat kSimParams{"sim-params", 1};
inline constexpr FileFormat kLocalOptions{"local-options", 1};
inline constexpr FileFormat kLab{"lab", 1};
inline constexpr FileFormat kVision{"vision", 1};
inline constexpr FileFormat kTagTable{"tag-table", 1};
inline constexpr FileFormat kCameraSetup{"camera-setup", 1};
inline constexpr FileFormat kCameraCalibration{"camera-calibration", 1};
inline constexpr FileFormat kCoils{"coils", 1};
inline constexpr FileFormat kCoilCalibration{"coil-calibration", 1};
inline constexpr FileFormat kTraces{"traces", 1};
inline constexpr FileFormat kResult{"result", 1};
inline constexpr FileFormat kProvenance{"provenance", 1};
/// Lines of results files (JSON Lines), not files of their own.
inline constexpr FileFormat kExperimentRecord{"experiment-record", 1};
inline constexpr FileFormat kHilRecord{"hil-record", 1};
}  // namespace formats

/// Every kind of file above (not the record kinds), in the order of docs/formats.md.
const std::vector<FileFormat>& all_file_formats();

/// "configuration/1".
std::string format_tag(FileFormat format);

/// The object's stated format, if it has a "format" member; a malformed one (not
/// "KIND/VERSION" with VERSION ≥ 1) is a UserError at /format.
std::optional<std::pair<std::string, int>> stated_format(const JsonReader& in);

/// Checks the "format" member of the object `in`, if it has one, against `accepted`: another
/// kind, or a newer version, is a UserError at /format.
void check_format(const JsonReader& in, std::initializer_list<FileFormat> accepted);

/// Parses `path` as read_json_file does, checks its "format" member against `accepted` (another
/// kind, or a newer version, is a UserError naming the file) and returns the document without it.
nlohmann::json read_json_document(const std::filesystem::path& path, std::initializer_list<FileFormat> accepted);

/// `value` (an object) with "format" set to `format`.
nlohmann::json with_format(nlohmann::json value, FileFormat format);

/// write_json_file of with_format(value, format).
void write_json_document(const std::filesystem::path& path, FileFormat format, const nlohmann::json& value);

}  // namespace mmc
