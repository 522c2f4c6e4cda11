// mmc check FILE...: whether each file is a valid mmc JSON file of its kind — by the project's
// JSON Schema, then by the reader mmc itself uses; a results file (.jsonl) line by line.

#include <algorithm>
#include <functional>
#include <iostream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "coil_driver/calibration_file.hpp"
#include "coil_driver/coil_config.hpp"
#include "core/error.hpp"
#include "core/file_format.hpp"
#include "core/json_io.hpp"
#include "core/json_lines.hpp"
#include "core/json_reader.hpp"
#include "planner/experiment_record.hpp"
#include "planner/local_planner_options.hpp"
#include "planner/plan_json.hpp"
#include "sim/render/cube_traces.hpp"
#include "sim/sim_params.hpp"
#include "tools/app/check/schema_validation.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/mmc/commands.hpp"
#include "tools/analysis/hil/hil_record.hpp"
#include "tools/lab/config/lab_config.hpp"
#include "vision/vision_config.hpp"
#include "vision/vision_json.hpp"

namespace mmc::tools {
namespace {

using Reader = std::function<void(const std::filesystem::path&)>;

// The reader of each kind; none for the kinds mmc writes only for people and scripts.
const std::map<std::string_view, Reader>& readers() {
  static const std::map<std::string_view, Reader> table = {
      {formats::kTarget.kind, [](const auto& p) { read_target_file(p); }},
      {formats::kConfiguration.kind, [](const auto& p) { read_configuration_file(p); }},
      {formats::kMotions.kind, [](const auto& p) { read_motions_file(p); }},
      {formats::kPlan.kind, [](const auto& p) { planner::read_replayable_file(p); }},
      {formats::kLocalPlan.kind, [](const auto& p) { planner::read_replayable_file(p); }},
      {formats::kSimParams.kind, [](const auto& p) { sim::read_sim_params_file(p); }},
      {formats::kLocalOptions.kind, [](const auto& p) { planner::read_local_planner_options_file(p); }},
      {formats::kLab.kind, [](const auto& p) { lab::read_lab_config(p); }},
      {formats::kVision.kind, [](const auto& p) { vision::read_vision_config(p); }},
      {formats::kTagTable.kind, [](const auto& p) { vision::read_tag_table_file(p); }},
      {formats::kCameraSetup.kind, [](const auto& p) { vision::read_calibration_setup(p); }},
      {formats::kCameraCalibration.kind, [](const auto& p) { vision::read_calibration_file(p); }},
      {formats::kCoils.kind, [](const auto& p) { coil::read_coil_driver_config(p); }},
      {formats::kCoilCalibration.kind, [](const auto& p) { coil::read_calibration_file(p); }},
      {formats::kTraces.kind, [](const auto& p) { sim::read_cube_traces_file(p); }},
  };
  return table;
}

std::string kind_list() {
  std::string list;
  for (const FileFormat& f : all_file_formats()) list += (list.empty() ? "" : ", ") + std::string(f.kind);
  return list;
}

// The kind a file states, or the one it was told, or the only kind whose schema it satisfies.
std::string kind_of(const nlohmann::json& doc, const std::string& source, const std::optional<std::string>& told) {
  const auto stated = stated_format(JsonReader(doc, source));
  if (stated && told && stated->first != *told) {
    throw UserError(source + ": /format: this is a " + stated->first + " file, not a " + *told);
  }
  if (stated) return stated->first;
  if (told) return *told;
  std::vector<std::string> fits;
  for (const FileFormat& f : all_file_formats()) {
    if (check::schema_errors(doc, f.kind).empty()) fits.emplace_back(f.kind);
  }
  if (fits.size() == 1) return fits.front();
  throw UserError(source + ": it has no \"format\" member and " +
                  (fits.empty() ? std::string("fits no schema") : "fits several schemas") +
                  "; name its kind with --kind (" + kind_list() + ")");
}

// Checks one file: prints "FILE: ok (...)" or its errors; true when it is valid.
bool check_file(const std::filesystem::path& path, const std::optional<std::string>& told) {
  const std::string source = path.string();
  try {
    const nlohmann::json doc = read_json_file(path);
    const std::string kind = kind_of(doc, source, told);
    const auto format = std::find_if(all_file_formats().begin(), all_file_formats().end(),
                                     [&](const FileFormat& f) { return f.kind == kind; });
    if (format == all_file_formats().end()) throw UserError(source + ": /format: unknown kind \"" + kind + "\" (" + kind_list() + ")");
    const std::vector<std::string> errors = check::schema_errors(doc, kind);
    for (const std::string& e : errors) std::cout << source << ": " << e << "\n";
    if (!errors.empty()) return false;
    // The reader also checks what a schema cannot: ranges between keys, shapes, replays, the files named.
    std::string how = "schema";
    if (const auto reader = readers().find(kind); reader != readers().end()) {
      reader->second(path);
      how += " and reader";
    } else {
      read_json_document(path, {*format});  // refuses a version newer than this mmc's, which the schema lets through
    }
    std::cout << source << ": ok (" << kind << ", " << how << ")\n";
    return true;
  } catch (const UserError& e) {
    std::cout << e.what() << "\n";
    return false;
  }
}

// Checks a results file: every line with the reader of its record's kind (the schema has no
// definitions for records), and no instance twice, as `mmc report` requires. Prints each error,
// then "FILE: ok (...)" when there was none; true when it is valid.
bool check_results_file(const std::filesystem::path& path) {
  const std::string source = path.string();
  try {
    const JsonLinesContents contents = read_json_lines(path, "a results file");
    int experiments = 0;
    int hils = 0;
    bool valid = !contents.lines.empty();
    if (!valid) std::cout << source << ": no records in it\n";
    std::set<std::string> keys;
    for (const JsonLine& line : contents.lines) {
      const std::string where = source + ":" + std::to_string(line.line);
      try {
        const JsonReader in(line.value, where);
        const bool hil = hil::is_hil_record(line.value);
        const std::string key = hil ? hil::hil_record_from_json(in).instance.key()
                                    : planner::experiment_record_from_json(in).instance.key();
        ++(hil ? hils : experiments);
        if (!keys.insert(key).second) throw UserError(where + ": instance " + key + " is on an earlier line too");
      } catch (const UserError& e) {
        std::cout << e.what() << "\n";
        valid = false;
      }
    }
    if (contents.incomplete_line != 0) {
      std::cout << source << ":" << contents.incomplete_line
                << ": cut short (a run killed while writing it): resuming the run does that instance again\n";
    }
    if (valid) {
      std::string counts;
      if (experiments > 0) counts = std::to_string(experiments) + " experiment-record";
      if (hils > 0) counts += (counts.empty() ? "" : " and ") + std::to_string(hils) + " hil-record";
      std::cout << source << ": ok (" << counts << " lines, reader)\n";
    }
    return valid;
  } catch (const UserError& e) {
    std::cout << e.what() << "\n";
    return false;
  }
}

}  // namespace

int run_check(const Args& args) {
  cli::ArgParser p("mmc check", "Check mmc JSON files: each against its definition in the project's JSON "
                                "Schema (docs/schemas/mmc.schema.json), then with the reader mmc uses. "
                                "A file's kind comes from its \"format\" member (\"KIND/VERSION\"), from "
                                "--kind, or from the only schema it fits. A file ending in .jsonl is a results "
                                "file: each line is read as the record it states. Exit 0 when every file is valid, "
                                "2 when one is not.");
  p.add_positional("FILE", "JSON files (and .jsonl results files) to check", true);
  p.add_option("--kind", "KIND", "the kind of every file without a \"format\" member: " + kind_list());
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  std::optional<std::string> told;
  if (p.has("--kind")) {
    told = p.get("--kind");
    const bool known = std::any_of(all_file_formats().begin(), all_file_formats().end(),
                                   [&](const FileFormat& f) { return f.kind == *told; });
    if (!known) throw cli::UsageError("mmc check: --kind \"" + *told + "\" is none of " + kind_list());
  }
  bool all_valid = true;
  for (const std::string& file : p.positionals("FILE")) {
    const std::filesystem::path path(file);
    all_valid = (path.extension() == ".jsonl" ? check_results_file(path) : check_file(path, told)) && all_valid;
  }
  return all_valid ? cli::kExitOk : cli::kExitUsage;
}

}  // namespace mmc::tools
