// `mmc experiment` (tools/app/mmc/experiment_command.cpp) end to end: a small run and its rerun,
// shards from flags and from SLURM's variables, silence when piped, and bad arguments.

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/mmc_command.hpp"
#include "tests/support/temp_dir.hpp"

namespace mmc {
namespace {

using ::testing::HasSubstr;

// Runs `mmc experiment args...` with the SLURM array variables of the test's own environment
// removed and `variables` ("NAME=value") set instead.
testing::ProcessResult experiment(std::vector<std::string> args, const std::vector<std::string>& variables = {}) {
  std::vector<std::string> argv = {"/usr/bin/env"};
  for (const char* name : {"SLURM_ARRAY_TASK_ID", "SLURM_ARRAY_TASK_COUNT", "SLURM_ARRAY_TASK_MIN", "SLURM_ARRAY_TASK_MAX"}) {
    argv.insert(argv.end(), {"-u", name});
  }
  argv.insert(argv.end(), variables.begin(), variables.end());
  argv.insert(argv.end(), {MMC_BINARY, "experiment"});
  argv.insert(argv.end(), args.begin(), args.end());
  return testing::run_process(argv);
}

std::vector<nlohmann::json> lines_of(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  return lines;
}

TEST(MmcExperiment, PlansTheSuiteIntoJsonLinesAndResumes) {
  testing::TempDir dir;
  const auto out = dir.path() / "size.jsonl";
  const std::vector<std::string> args = {"--suite", "size", "--points", "n=5", "--samples", "1", "--strategies",
                                         "grow-largest", "--timeout", "60", "--out", out.string()};
  const auto first = experiment(args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(first.err, "");  // no progress line when stderr is not a terminal
  EXPECT_THAT(first.out, HasSubstr("1 instances, 0 already in " + out.string() + ", 1 planned"));
  const auto lines = lines_of(out);
  ASSERT_EQ(lines.size(), 1u);
  const nlohmann::json& line = lines[0];
  EXPECT_EQ(line["key"], "size/n=5/0/seed=1/grow-largest");
  EXPECT_EQ(line["suite"], "size");
  EXPECT_EQ(line["strategy"], "grow-largest");
  EXPECT_EQ(line["parameters"]["n"], 5);
  EXPECT_EQ(line["parameters"]["n_red"], 2);
  EXPECT_EQ(line["timeout_s"], 60.0);
  EXPECT_EQ(line["start"]["cubes"].size(), 5u);
  for (const char* key : {"success", "failure", "timeout", "planning_time_s", "planning_cpu_s", "cost", "n_local", "n_config",
                          "n_plan_stack", "tcsa_nodes", "tcsa_edges", "local_outcomes", "seed"}) {
    EXPECT_TRUE(line.contains(key)) << key;
  }

  const auto again = experiment(args);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_THAT(again.out, HasSubstr("1 already in"));
  EXPECT_THAT(again.out, HasSubstr("0 planned"));
  EXPECT_EQ(lines_of(out).size(), 1u);
}

TEST(MmcExperiment, ShardsComeFromTheFlagOrFromSlurm) {
  testing::TempDir dir;
  const std::string pattern = (dir.path() / "ratio{shard}.jsonl").string();
  const std::vector<std::string> args = {"--suite", "ratio", "--samples", "2", "--dry-run", "--out", pattern};
  const auto whole = experiment(args);
  ASSERT_EQ(whole.exit_code, 0) << whole.err;
  EXPECT_THAT(whole.out, HasSubstr("66 instances, 66 in shard 0/1, results in " + (dir.path() / "ratio.jsonl").string()));
  EXPECT_THAT(whole.out, HasSubstr("n_red=0 n_red=1"));

  const auto slurm = experiment(args, {"SLURM_ARRAY_TASK_ID=1", "SLURM_ARRAY_TASK_COUNT=4"});
  ASSERT_EQ(slurm.exit_code, 0) << slurm.err;
  EXPECT_THAT(slurm.out, HasSubstr("66 instances, 17 in shard 1/4, results in " +
                                   (dir.path() / "ratio.shard-1-of-4.jsonl").string()));
  const auto min_max = experiment(args, {"SLURM_ARRAY_TASK_ID=12", "SLURM_ARRAY_TASK_MIN=10", "SLURM_ARRAY_TASK_MAX=14"});
  ASSERT_EQ(min_max.exit_code, 0) << min_max.err;
  EXPECT_THAT(min_max.out, HasSubstr("13 in shard 2/5"));

  std::vector<std::string> flagged = args;
  flagged.insert(flagged.end(), {"--shard", "0/3"});
  const auto flag_wins = experiment(flagged, {"SLURM_ARRAY_TASK_ID=1", "SLURM_ARRAY_TASK_COUNT=4"});
  ASSERT_EQ(flag_wins.exit_code, 0) << flag_wins.err;
  EXPECT_THAT(flag_wins.out, HasSubstr("22 in shard 0/3"));
}

TEST(MmcExperiment, BadArgumentsExitTwoWithAMessage) {
  const auto expect_usage = [](const std::vector<std::string>& args, const std::string& message,
                               const std::vector<std::string>& variables = {}) {
    const auto r = experiment(args, variables);
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_THAT(r.err, HasSubstr(message));
  };
  expect_usage({"--suite", "sizes", "--dry-run"}, "size|shapes|workspace|ratio|reliability");
  expect_usage({"--dry-run"}, "--suite");
  expect_usage({"--suite", "size", "--shard", "2/2", "--dry-run"}, "--shard must be I/N");
  expect_usage({"--suite", "size", "--strategies", "min-dist,fastest", "--dry-run"}, "\"fastest\"");
  expect_usage({"--suite", "size", "--strategies", "min-dist,min-dist", "--dry-run"}, "\"min-dist\" is in the list twice");
  expect_usage({"--suite", "size", "--points", "n=4", "--dry-run"}, "n=5, n=6");
  expect_usage({"--suite", "size", "--samples", "0", "--dry-run"}, "--samples");
  expect_usage({"--suite", "size", "--timeout", "-1", "--dry-run"}, "--timeout");
  expect_usage({"--suite", "size", "--jobs", "0", "--dry-run"}, "--jobs");
  expect_usage({"--suite", "size", "--dry-run"}, "SLURM_ARRAY_TASK_ID", {"SLURM_ARRAY_TASK_ID=oops", "SLURM_ARRAY_TASK_COUNT=3"});
}

}  // namespace
}  // namespace mmc
