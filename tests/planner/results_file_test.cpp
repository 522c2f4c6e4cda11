// Experiment records and results files: round trips, incomplete last lines, and bad lines.

#include "planner/results_file.hpp"

#include <fstream>
#include <tuple>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "tests/support/file_text.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/user_error.hpp"

namespace mmc::planner {
namespace {

using ::testing::HasSubstr;

ExperimentRecord sample_record(int sample, bool success) {
  const ParameterPoint point{0, "n=3", {3, 1, 20.0, 20.0, "", ""}};
  SuiteOptions options;
  options.strategies = {Strategy::kGrowLargest};
  const Instance instance = point_instances(Suite::kSize, point, sample, options).front();
  GlobalPlan plan;
  plan.success = success;
  plan.failure = success ? "" : "no connection option left to try";
  plan.planning_time_s = 0.25 + sample;
  if (success) plan.motions = {Rotate{0.5}, PivotWalk{0.7, 6}, Wait{0.5}, PivotWalk{-0.3, 2}, Rotate{-0.2}};
  plan.cost = success ? 12.5 : 0.0;
  plan.n_local = 4;
  plan.n_config = 3;
  plan.tcsa_nodes = 5;
  plan.tcsa_edges = 7;
  plan.local_outcomes = {{"success", 2}, {"stuck", 2}};
  ExperimentRecord r = make_record(instance, 30.0, instance_features(instance.target.shape, instance.start, 5.0, {}), true, plan);
  if (success) {
    r.replay = PlanTruth{true, true};
    r.open_loop = {{0.05, 10, 9}, {0.2, 10, 4}};
  }
  return r;
}

std::string line_of(const ExperimentRecord& r) { return to_json(r).dump() + "\n"; }

void write(const std::filesystem::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

TEST(ExperimentRecord, JsonRoundTripIsExact) {
  for (const bool success : {true, false}) {
    const ExperimentRecord r = sample_record(2, success);
    const nlohmann::json j = nlohmann::json::parse(to_json(r).dump());
    EXPECT_EQ(experiment_record_from_json(JsonReader(j, "line")), r);
    EXPECT_EQ(j["failure"].is_null(), success);
    EXPECT_EQ(j["key"], "size/n=3/2/seed=1/grow-largest");
    EXPECT_EQ(j["n_plan_stack"], 0);
    EXPECT_EQ(j["replay"].is_null(), !success);
    EXPECT_EQ(j["steps"]["rotations"], success ? 2 : 0);
    EXPECT_EQ(j["steps"]["cycles"], success ? 8 : 0);
  }
  // Lines written before records had steps read without them; a steps object must be whole.
  nlohmann::json older = nlohmann::json::parse(to_json(sample_record(2, true)).dump());
  older.erase("steps");
  ExperimentRecord without = sample_record(2, true);
  without.steps.reset();
  EXPECT_EQ(experiment_record_from_json(JsonReader(older, "line")), without);
  older["steps"] = {{"rotations", 2}};
  EXPECT_THROW(experiment_record_from_json(JsonReader(older, "line")), UserError);
  // A success without its replay, or a failure with open-loop replays, is not a record.
  nlohmann::json j = nlohmann::json::parse(to_json(sample_record(2, true)).dump());
  j["replay"] = nullptr;
  EXPECT_THROW(experiment_record_from_json(JsonReader(j, "line")), UserError);
  j = nlohmann::json::parse(to_json(sample_record(2, true)).dump());
  j["open_loop"][0]["assembled"] = 11;
  EXPECT_THROW(experiment_record_from_json(JsonReader(j, "line")), UserError);
  // The parameters a report groups by must be the target's.
  for (const auto& [key, value, says] : {std::tuple{"n", -5, "/parameters/n: the target has 3 cubes"},
                                         std::tuple{"n_red", 2, "/parameters/n_red: the target has 1 red cubes"}}) {
    j = nlohmann::json::parse(to_json(sample_record(2, true)).dump());
    j["parameters"][key] = value;
    EXPECT_THAT(testing::user_error_of([&] { experiment_record_from_json(JsonReader(j, "line")); }),
                ::testing::HasSubstr(says));
  }
}

TEST(ExperimentRecord, ARecordStatesItsFormatFirstAndANewerOneIsRefused) {
  const nlohmann::ordered_json written = to_json(sample_record(2, true));
  EXPECT_EQ(written.begin().key(), "format");
  EXPECT_EQ(written.at("format"), "experiment-record/1");
  nlohmann::json j = nlohmann::json::parse(written.dump());
  j["format"] = "experiment-record/2";
  EXPECT_THAT(testing::user_error_of([&] { experiment_record_from_json(JsonReader(j, "results.jsonl:3")); }),
              ::testing::HasSubstr("results.jsonl:3: /format: \"experiment-record/2\" is newer than this mmc reads"));
  j.erase("format");  // lines written before records had one
  EXPECT_EQ(experiment_record_from_json(JsonReader(j, "line")), sample_record(2, true));
}

TEST(ExperimentRecord, TimeoutMeansFailingAtTheTimeLimit) {
  SuiteOptions options;
  const Instance instance = point_instances(Suite::kSize, {0, "n=3", {3, 1, 20.0, 20.0, "", ""}}, 0, options).front();
  GlobalPlan plan;
  plan.failure = "time limit";
  plan.planning_time_s = 30.0004;
  EXPECT_TRUE(make_record(instance, 30.0, {}, true, plan).timeout);
  plan.failure = "no connection option left to try";
  plan.planning_time_s = 12.0;
  EXPECT_FALSE(make_record(instance, 30.0, {}, true, plan).timeout);
}

TEST(ResultsFile, ReadsEveryLineAndSkipsBlankOnes) {
  testing::TempDir dir;
  const auto path = dir.path() / "r.jsonl";
  write(path, line_of(sample_record(0, true)) + "\n  \n" + line_of(sample_record(1, false)));
  const ResultsContents c = read_results_file(path);
  ASSERT_EQ(c.lines.size(), 2u);
  EXPECT_EQ(c.lines[0].line, 1u);
  EXPECT_EQ(c.lines[1].line, 4u);
  EXPECT_EQ(c.lines[1].record, sample_record(1, false));
  EXPECT_EQ(c.incomplete_line, 0u);
  EXPECT_FALSE(read_json_lines(path, "r").missing_final_newline);
}

TEST(ResultsFile, AnIncompleteLastLineIsCutOffBeforeAppending) {
  testing::TempDir dir;
  const auto path = dir.path() / "r.jsonl";
  const std::string first = line_of(sample_record(0, true));
  const std::string cut = line_of(sample_record(1, true)).substr(0, 200);
  write(path, first + cut);
  const ResultsContents c = read_results_file(path);
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_EQ(c.incomplete_line, 2u);
  EXPECT_EQ(read_json_lines(path, "r").kept_bytes, first.size());
  {
    ResultsWriter writer(path);
    EXPECT_EQ(writer.existing().incomplete_line, 2u);
    EXPECT_EQ(writer.existing().lines.size(), 1u);
    writer.append(sample_record(2, false));
  }
  EXPECT_EQ(testing::file_text(path), first + line_of(sample_record(2, false)));
}

TEST(ResultsFile, ACompleteLastLineWithoutNewlineIsKept) {
  testing::TempDir dir;
  const auto path = dir.path() / "r.jsonl";
  std::string last = line_of(sample_record(0, true));
  last.pop_back();
  write(path, last);
  const ResultsContents c = read_results_file(path);
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_TRUE(read_json_lines(path, "r").missing_final_newline);
  {
    ResultsWriter writer(path);
    writer.append(sample_record(1, true));
  }
  EXPECT_EQ(testing::file_text(path), last + "\n" + line_of(sample_record(1, true)));
}

TEST(ResultsFile, AWriterCreatesTheFileAndLocksOutOtherWriters) {
  testing::TempDir dir;
  const auto path = dir.path() / "new.jsonl";
  ResultsWriter writer(path);
  EXPECT_TRUE(writer.existing().lines.empty());
  writer.append(sample_record(0, true));
  try {
    ResultsWriter second(path);
    FAIL() << "two writers on one file";
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string() + ": another run is writing"));
  }
  EXPECT_EQ(testing::file_text(path), line_of(sample_record(0, true)));
}

TEST(ResultsFile, BadLinesNameFileAndLine) {
  testing::TempDir dir;
  const auto path = dir.path() / "bad.jsonl";
  const auto expect_error = [&](const std::string& text, const std::string& what) {
    write(path, text);
    try {
      read_results_file(path);
      FAIL() << "accepted: " << text.substr(0, 80);
    } catch (const UserError& e) {
      EXPECT_THAT(e.what(), HasSubstr(what));
    }
  };
  const std::string good = line_of(sample_record(0, true));
  // A cut line that is not the last is damage, not an interrupted write.
  expect_error(good + good.substr(0, 100) + "\n" + good, path.string() + ":2: not a JSON object");
  // So is a last line without its newline that no record begins like.
  expect_error(good + "garbage", path.string() + ":2: not a JSON object");
  expect_error(good + "{\"key\": ]", path.string() + ":2: not a JSON object");
  try {
    read_results_file(dir.path());
    ADD_FAILURE() << "read a directory";
  } catch (const UserError& e) {
    EXPECT_EQ(std::string(e.what()), dir.path().string() + ": a directory, not an experiment results file");
  }
  nlohmann::json extra = nlohmann::json::parse(good);
  extra["colour"] = "green";
  expect_error(good + extra.dump() + "\n", path.string() + ":2");
  expect_error(good + extra.dump() + "\n", "colour");
  nlohmann::json missing = nlohmann::json::parse(good);
  missing.erase("cost");
  expect_error(missing.dump() + "\n", path.string() + ":1");
  nlohmann::json wrong = nlohmann::json::parse(good);
  wrong["strategy"] = "fastest";
  expect_error(good + good + wrong.dump() + "\n", path.string() + ":3: /strategy: unknown strategy");
  EXPECT_THROW(read_results_file(dir.path() / "absent.jsonl"), UserError);
}

}  // namespace
}  // namespace mmc::planner
