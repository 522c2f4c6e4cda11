// `mmc check` (tools/app/mmc/check_command.cpp): the shipped examples and results are valid; a broken file, a newer one, a file of
// another kind and a broken results line are named with what is wrong, exit 2.

#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/json_reader.hpp"
#include "tests/support/mmc_command.hpp"
#include "tests/support/temp_dir.hpp"

namespace mmc {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

const std::filesystem::path kExamples = std::filesystem::path(MMC_SOURCE_DIR) / "tools/examples";
constexpr auto mmc = testing::run_mmc;

TEST(MmcCheck, EveryShippedExampleStatesItsKindAndIsValid) {
  int seen = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kExamples)) {
    if (entry.path().extension() != ".json") continue;
    const auto r = mmc({"check", entry.path().string()});
    EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
    EXPECT_THAT(r.out, HasSubstr(": ok (")) << entry.path();
    EXPECT_TRUE(read_json_file(entry.path()).contains("format")) << entry.path();
    ++seen;
  }
  EXPECT_GE(seen, 25);
}

TEST(MmcCheck, SchemaErrorsNameThePlaceAndEveryFileIsReported) {
  testing::TempDir dir;
  nlohmann::json config = read_json_file(kExamples / "configurations/two_cubes.json");
  config["cubes"][1]["type"] = "green";
  config.erase("workspace");
  write_json_file(dir.path() / "bad.json", config);
  const auto good = (kExamples / "targets/l_tetromino.json").string();
  const auto r = mmc({"check", (dir.path() / "bad.json").string(), good});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.out, HasSubstr("bad.json: /cubes/1/type: "));
  EXPECT_THAT(r.out, HasSubstr("bad.json: /: Missing required property 'workspace'"));
  EXPECT_THAT(r.out, Not(HasSubstr("Failed to validate item")));
  EXPECT_THAT(r.out, HasSubstr("l_tetromino.json: ok (target, schema and reader)"));
}

TEST(MmcCheck, LabSideFilesAreCheckedByTheSchemaToo) {
  testing::TempDir dir;
  nlohmann::json vision = read_json_file(kExamples / "vision/vision.json");
  vision["source"] = {{"lcm", "MMC_CAMERA"}, {"video", "v.avi"}};  // one source, not two
  vision["tracking"]["position_gain"] = 1.5;
  write_json_file(dir.path() / "vision.json", vision);
  const auto r = mmc({"check", (dir.path() / "vision.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.out, HasSubstr("vision.json: /tracking/position_gain: "));
  EXPECT_THAT(r.out, HasSubstr("vision.json: /source"));
  const auto tags = mmc({"check", (kExamples / "vision/tags.json").string()});
  EXPECT_THAT(tags.out, HasSubstr("ok (tag-table, schema and reader)"));
}

TEST(MmcCheck, LabCoilsAndRunFilesAreCheckedByTheSchema) {
  auto r = mmc({"check", (kExamples / "lab/sim_lab.json").string(), (kExamples / "coils/coils.json").string()});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("sim_lab.json: ok (lab, schema and reader)"));
  EXPECT_THAT(r.out, HasSubstr("coils.json: ok (coils, schema and reader)"));
  testing::TempDir dir;
  nlohmann::json lab = read_json_file(kExamples / "lab/sim_lab.json");
  lab["executor"]["drift"] = 20;
  write_json_file(dir.path() / "lab.json", lab);
  r = mmc({"check", (dir.path() / "lab.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.out, HasSubstr("lab.json: /executor/drift: "));
  // provenance.json has no reader of its own: the schema and the format version check it.
  const nlohmann::json provenance = {{"format", "provenance/1"},
                                     {"mmc_version", "0.1.0"},
                                     {"config",
                                      {{"lab.json", "/lab/lab.json"},
                                       {"vision.json", "/lab/vision.json"},
                                       {"tags.json", "/lab/tags.json"},
                                       {"camera_calibration.json", "/lab/calibration.json"}}}};
  write_json_file(dir.path() / "provenance.json", provenance);
  r = mmc({"check", (dir.path() / "provenance.json").string()});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("provenance.json: ok (provenance, schema)"));
}

TEST(MmcCheck, TheReaderCatchesWhatTheSchemaCannot) {
  testing::TempDir dir;
  nlohmann::json config = read_json_file(kExamples / "configurations/two_cubes.json");
  config["cubes"][1]["x"] = config["cubes"][0]["x"];
  config["cubes"][1]["y"] = config["cubes"][0]["y"];
  write_json_file(dir.path() / "overlap.json", config);
  const auto r = mmc({"check", (dir.path() / "overlap.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.out, HasSubstr("overlap.json: /cubes/1: cube overlaps cube 0"));
}

TEST(MmcCheck, NewerFilesOtherKindsAndUnknownKindsAreRefusedClearly) {
  testing::TempDir dir;
  nlohmann::json config = read_json_file(kExamples / "configurations/two_cubes.json");
  config["format"] = "configuration/9";
  write_json_file(dir.path() / "newer.json", config);
  auto r = mmc({"check", (dir.path() / "newer.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.out, HasSubstr("\"configuration/9\" is newer than this mmc reads (configuration/1)"));
  r = mmc({"check", "--kind", "target", (kExamples / "configurations/two_cubes.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.out, HasSubstr("this is a configuration file, not a target"));
  r = mmc({"check", "--kind", "teapot", (kExamples / "configurations/two_cubes.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--kind \"teapot\" is none of target, configuration"));
  config.erase("format");
  config["format"] = "teapot/1";
  write_json_file(dir.path() / "teapot.json", config);
  r = mmc({"check", (dir.path() / "teapot.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.out, HasSubstr("unknown kind \"teapot\""));
}

TEST(MmcCheck, AFileWithoutAFormatIsCheckedAsTheOnlyKindItFits) {
  testing::TempDir dir;
  nlohmann::json target = read_json_file(kExamples / "targets/l_tetromino.json");
  target.erase("format");
  write_json_file(dir.path() / "t.json", target);
  auto r = mmc({"check", (dir.path() / "t.json").string()});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("ok (target, schema and reader)"));
  write_json_file(dir.path() / "empty.json", nlohmann::json::object());  // sim-params and local-options both
  r = mmc({"check", (dir.path() / "empty.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.out, HasSubstr("fits several schemas; name its kind with --kind"));
  r = mmc({"check", "--kind", "sim-params", (dir.path() / "empty.json").string()});
  EXPECT_EQ(r.exit_code, 0) << r.out;
}

TEST(MmcCheck, ResultsFilesAreCheckedLineByLine) {
  const std::filesystem::path results = std::filesystem::path(MMC_SOURCE_DIR) / "results";
  auto r = mmc({"check", (results / "size.jsonl").string(), (results / "hil/hil_n8.jsonl").string()});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("size.jsonl: ok (48 experiment-record lines, reader)"));
  EXPECT_THAT(r.out, HasSubstr("hil_n8.jsonl: ok (60 hil-record lines, reader)"));
  // Line 2 lacks a key, line 3 repeats line 1, line 4 was cut short by a killed run.
  std::ifstream in(results / "size.jsonl");
  std::string first;
  std::getline(in, first);
  nlohmann::json broken = nlohmann::json::parse(first);
  broken["key"] = "size/n=5/1/seed=1/min-dist";
  broken.erase("success");
  testing::TempDir dir;
  std::ofstream(dir.path() / "run.jsonl") << first << "\n" << broken.dump() << "\n" << first << "\n" << first.substr(0, 40);
  r = mmc({"check", (dir.path() / "run.jsonl").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.out, HasSubstr("run.jsonl:2: "));
  EXPECT_THAT(r.out, HasSubstr("success"));
  EXPECT_THAT(r.out, HasSubstr("run.jsonl:3: instance size/n=5/0/seed=1/min-dist is on an earlier line too"));
  EXPECT_THAT(r.out, HasSubstr("run.jsonl:4: cut short"));
  EXPECT_THAT(r.out, Not(HasSubstr(": ok (")));
  std::ofstream(dir.path() / "garbage.jsonl") << first << "\nnot json\n";
  r = mmc({"check", (dir.path() / "garbage.jsonl").string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.out, HasSubstr("garbage.jsonl:2: "));
}

// `mmc view` (tools/app/mmc/view_command.cpp) refuses what it cannot serve before it opens the
// bus; tests/lab/live_view_test.cpp runs it against a lab.
TEST(MmcView, ABadAddressOrLabIsNamedAndExitsTwo) {
  const std::string lab = (kExamples / "lab/sim_lab.json").string();
  for (const char* bad : {"8080", "127.0.0.1:", "127.0.0.1:99999", "127.0.0.1:80x"}) {
    const auto r = mmc({"view", "--lab", lab, "--http", bad});
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_THAT(r.err, HasSubstr("is not HOST:PORT")) << bad;
  }
  const auto missing = mmc({"view", "--lab", "/no/such/lab.json"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("/no/such/lab.json"));
}

}  // namespace
}  // namespace mmc
