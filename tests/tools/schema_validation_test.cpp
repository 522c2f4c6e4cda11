// The built-in JSON Schema (tools/app/check/schema_text.hpp) and validation against it
// (tools/app/check/schema_validation.hpp), without the mmc binary.

#include "tools/app/check/schema_validation.hpp"

#include <filesystem>
#include <map>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/file_format.hpp"
#include "core/json_reader.hpp"
#include "core/version.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/app/check/schema_text.hpp"
#include "tools/lab/config/lab_bundle.hpp"

namespace mmc::check {
namespace {

const std::filesystem::path kExamples = std::filesystem::path(MMC_SOURCE_DIR) / "tools/examples";

// Whether one of `errors` is about the value at `pointer` (and, when given, mentions `word`).
bool names(const std::vector<std::string>& errors, const std::string& pointer, const std::string& word = "") {
  for (const std::string& e : errors) {
    if (e.rfind(pointer + ": ", 0) == 0 && e.find(word) != std::string::npos) return true;
  }
  return false;
}

// A result.json as mmcd writes it (result_json in tools/lab/daemon/daemon.cpp).
nlohmann::json mmcd_result() {
  return {{"format", "result/1"},
          {"mmc_version", std::string(mmc_version())},
          {"goal", "domino"},
          {"finished", true},
          {"assembled", true},
          {"played", false},
          {"failure", nullptr},
          {"plans", 1},
          {"replans", 0},
          {"local_replans", 2},
          {"separations", 0},
          {"stale_plans", 0},
          {"executed_cost", 12.5},
          {"goal_wall_time_s", 41.2},
          {"goal_lab_time_s", 123.6},
          {"final_structures", "1x[RB]"},
          {"mmcd_wall_time_s", 44.0},
          {"stopped_by_signal", 0},
          {"timed_out", false},
          {"node_failure", ""}};
}

TEST(SchemaValidation, TheBuiltInTextIsTheRepositorysSchema) {
  const nlohmann::json schema = nlohmann::json::parse(schema_text());
  EXPECT_EQ(schema.at("$schema"), "http://json-schema.org/draft-07/schema#");
  for (const FileFormat& f : all_file_formats()) EXPECT_TRUE(has_schema(f.kind)) << f.kind;
  EXPECT_FALSE(has_schema("teapot"));
}

TEST(SchemaValidation, ErrorsNameTheInnermostPlaceOnly) {
  const nlohmann::json good = {{"format", "target/1"}, {"cubes", {{{"x", 0}, {"y", 0}, {"type", "red"}}}}};
  EXPECT_TRUE(schema_errors(good, "target").empty());
  nlohmann::json bad = good;
  bad["cubes"][0]["type"] = "green";
  bad["colour"] = 1;
  const std::vector<std::string> errors = schema_errors(bad, "target");
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].rfind("/", 0), 0u);
  EXPECT_TRUE(names(errors, "/cubes/0/type"));
  EXPECT_TRUE(names(errors, "/", "colour"));
  bad = good;
  bad["format"] = "target";  // not KIND/VERSION
  EXPECT_FALSE(schema_errors(bad, "target").empty());
  EXPECT_THROW(schema_errors(good, "teapot"), std::logic_error);
}

TEST(SchemaValidation, EveryShippedExampleFitsItsKindsDefinition) {
  std::map<std::string, int> seen;  // files of each kind
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kExamples)) {
    if (entry.path().extension() != ".json") continue;
    const nlohmann::json doc = read_json_file(entry.path());
    const std::string format = doc.at("format");
    const std::string kind = format.substr(0, format.find('/'));
    const std::vector<std::string> errors = schema_errors(doc, kind);
    EXPECT_TRUE(errors.empty()) << entry.path() << ": " << (errors.empty() ? "" : errors.front());
    ++seen[kind];
  }
  EXPECT_GE(seen["lab"], 5);
  EXPECT_GE(seen["coils"], 2);
}

TEST(SchemaValidation, ALabFileIsCheckedForTypesRangesRequiredAndUnknownKeys) {
  const nlohmann::json lab = read_json_file(kExamples / "lab/sim_lab.json");
  const auto errors_with = [&](const auto& change) {
    nlohmann::json doc = lab;
    change(doc);
    return schema_errors(doc, "lab");
  };
  EXPECT_TRUE(names(errors_with([](auto& d) { d["time_scale"] = "3"; }), "/time_scale"));
  EXPECT_TRUE(names(errors_with([](auto& d) { d["executor"]["drift"] = 20; }), "/executor/drift"));
  EXPECT_TRUE(names(errors_with([](auto& d) { d.erase("lcm_url"); }), "/", "lcm_url"));
  EXPECT_TRUE(names(errors_with([](auto& d) { d["supervision"]["restarts"] = 1; }), "/supervision", "restarts"));
  EXPECT_TRUE(names(errors_with([](auto& d) { d["table"]["camera"]["jpeg_quality"] = 101; }),
                    "/table/camera/jpeg_quality"));
  EXPECT_TRUE(names(errors_with([](auto& d) { d["table"]["hand"] = nlohmann::json::object(); }), "/table/hand",
                    "delay"));
  // The lab's angular speed limit is the executor's, never the simulator parameters'.
  EXPECT_TRUE(names(errors_with([](auto& d) { d["sim_params"] = {{"max_angular_speed", 0.4}}; }),
                    "/sim_params/max_angular_speed"));
  // A real table is only its kind: the camera is vision.json's.
  const auto real_table = [](auto& d) {
    d["table"] = {{"kind", "real"}};
    d.erase("time_scale");
  };
  EXPECT_TRUE(errors_with(real_table).empty());
  EXPECT_TRUE(names(errors_with([&](auto& d) {
                      const nlohmann::json camera = d["table"]["camera"];
                      real_table(d);
                      d["table"]["camera"] = camera;
                    }),
                    "/table", "camera"));
}

TEST(SchemaValidation, ACoilsFileIsCheckedForItsCoilsLimitsAndBackend) {
  const nlohmann::json coils = read_json_file(kExamples / "coils/coils.json");
  const auto errors_with = [&](const auto& change) {
    nlohmann::json doc = coils;
    change(doc);
    return schema_errors(doc, "coils");
  };
  EXPECT_TRUE(names(errors_with([](auto& d) { d["max_field"] = 1.0; }), "/max_field"));
  EXPECT_TRUE(names(errors_with([](auto& d) { d["coils"].erase(2); }), "/coils"));
  EXPECT_TRUE(names(errors_with([](auto& d) { d["coils"][1]["thermal"].erase("ambient"); }), "/coils/1/thermal",
                    "ambient"));
  const auto serial = [&](const nlohmann::json& backend) {
    return errors_with([&](auto& d) { d["backend"] = backend; });
  };
  EXPECT_TRUE(names(serial({{"kind", "serial"}}), "/backend", "device"));
  EXPECT_TRUE(serial({{"kind", "serial"}, {"device", "/dev/ttyACM0"}, {"baud", 115200}}).empty());
  EXPECT_TRUE(names(serial({{"kind", "serial"}, {"device", "/dev/ttyACM0"}, {"baud", 1234}}), "/backend/baud"));
}

TEST(SchemaValidation, ResultAndProvenanceAsMmcdWritesThemAreValid) {
  nlohmann::json result = mmcd_result();
  EXPECT_TRUE(schema_errors(result, "result").empty());
  result["assembled"] = false;
  result["failure"] = "no plan within the time limit";
  EXPECT_TRUE(schema_errors(result, "result").empty());
  result.erase("node_failure");
  EXPECT_TRUE(names(schema_errors(result, "result"), "/", "node_failure"));

  // write_provenance in tools/lab/daemon/daemon.cpp: "config" is what copying the lab's files
  // into the record returned.
  const testing::TempDir dir;
  nlohmann::json provenance = {
      {"format", "provenance/1"},
      {"mmc_version", std::string(mmc_version())},
      {"config", lab::copy_lab_bundle(std::filesystem::path(MMC_SOURCE_DIR) / "tools/examples/lab/sim_lab.json", dir.path())}};
  EXPECT_TRUE(schema_errors(provenance, "provenance").empty()) << provenance.dump();
  EXPECT_TRUE(provenance["config"].contains("coils.json"));
  provenance["config"].erase("vision.json");
  EXPECT_TRUE(names(schema_errors(provenance, "provenance"), "/config", "vision.json"));
}

}  // namespace
}  // namespace mmc::check
