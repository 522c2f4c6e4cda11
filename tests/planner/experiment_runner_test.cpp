// The experiment runner: sharding, the SLURM variables, resuming, and independence of --jobs.
// Planning runs use instances of three cubes in a small workspace, a fraction of a second each.

#include "planner/experiment_runner.hpp"

#include <fstream>
#include <map>
#include <memory>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "planner/results_file.hpp"
#include "planner/shape_library.hpp"
#include "tests/support/shapes.hpp"
#include "tests/support/file_text.hpp"
#include "tests/support/temp_dir.hpp"

namespace mmc::planner {
namespace {

using ::testing::HasSubstr;

std::vector<std::string> keys(const std::vector<Instance>& instances) {
  std::vector<std::string> k;
  for (const Instance& i : instances) k.push_back(i.key());
  return k;
}

EnvironmentLookup table(std::map<std::string, std::string> values) {
  return [values](const std::string& name) -> std::optional<std::string> {
    const auto it = values.find(name);
    return it == values.end() ? std::nullopt : std::optional(it->second);
  };
}

TEST(Shards, ParseAndReject) {
  EXPECT_EQ(parse_shard("0/1"), (Shard{0, 1}));
  EXPECT_EQ(parse_shard("6/7"), (Shard{6, 7}));
  for (const char* bad : {"7/7", "-1/3", "1", "a/3", "1/0", "1/3x", ""}) {
    EXPECT_THROW(parse_shard(bad), UserError) << bad;
  }
  try {
    parse_shard("3/2");
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--shard must be I/N"));
  }
}

TEST(Shards, FromSlurmArrayVariables) {
  EXPECT_EQ(shard_from_slurm(table({})), std::nullopt);
  EXPECT_EQ(shard_from_slurm(table({{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "10"}})), (Shard{3, 10}));
  // Arrays numbered 5..9: task 7 is the third of five.
  EXPECT_EQ(shard_from_slurm(table({{"SLURM_ARRAY_TASK_ID", "7"}, {"SLURM_ARRAY_TASK_MIN", "5"}, {"SLURM_ARRAY_TASK_MAX", "9"}})),
            (Shard{2, 5}));
  EXPECT_THROW(shard_from_slurm(table({{"SLURM_ARRAY_TASK_ID", "x"}, {"SLURM_ARRAY_TASK_COUNT", "4"}})), UserError);
  EXPECT_THROW(shard_from_slurm(table({{"SLURM_ARRAY_TASK_ID", "4"}, {"SLURM_ARRAY_TASK_COUNT", "4"}})), UserError);
  try {
    shard_from_slurm(table({{"SLURM_ARRAY_TASK_ID", "2"}}));
    FAIL() << "a task id without a count was accepted";
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr("SLURM_ARRAY_TASK_COUNT"));
  }
}

TEST(Shards, PartitionTheInstancesExactly) {
  SuiteOptions options;
  options.samples = 1;
  const std::vector<Instance> all = suite_instances(Suite::kShapes, options);
  const std::vector<std::string> all_keys = keys(all);
  for (int n = 1; n <= 7; ++n) {
    std::multiset<std::string> union_of_shards;
    for (int i = 0; i < n; ++i) {
      const std::vector<Instance> shard = shard_instances(all, {i, n});
      EXPECT_NEAR(static_cast<double>(shard.size()), static_cast<double>(all.size()) / n, 1.0);
      for (const std::string& k : keys(shard)) union_of_shards.insert(k);
      if (n == 3) {
        // Strategies rotate, so even a shard count that divides the strategy count mixes them.
        std::set<Strategy> strategies;
        for (const Instance& s : shard) strategies.insert(s.strategy);
        EXPECT_EQ(strategies.size(), 3u);
      }
    }
    EXPECT_EQ(union_of_shards, std::multiset<std::string>(all_keys.begin(), all_keys.end())) << n << " shards";
  }
}

std::vector<Instance> tiny_instances() {
  SuiteOptions options;
  options.strategies = {Strategy::kMinDist, Strategy::kGrowSmallest};
  const ParameterPoint point{0, "n=3", {3, 1, 20.0, 20.0, "", ""}};
  std::vector<Instance> instances;
  for (int sample = 0; sample < 2; ++sample) {
    for (Instance& i : point_instances(Suite::kSize, point, sample, options)) instances.push_back(std::move(i));
  }
  return instances;
}

RunOptions run_options(int jobs, double timeout_s = 30.0) {
  RunOptions options;
  options.jobs = jobs;
  options.planning.timeout_s = timeout_s;
  return options;
}

// Each line without its measured planning times, by key: what must not depend on threads.
std::map<std::string, std::string> comparable_lines(const std::filesystem::path& path) {
  const ResultsContents contents = read_results_file(path);
  EXPECT_EQ(contents.incomplete_line, 0u);
  std::map<std::string, std::string> lines;
  for (const ResultsLine& line : contents.lines) {
    nlohmann::ordered_json j = to_json(line.record);
    j.erase("planning_time_s");
    j.erase("planning_cpu_s");
    const std::string key = line.record.instance.key();
    EXPECT_TRUE(lines.emplace(key, j.dump()).second) << "twice: " << key;
  }
  return lines;
}

// One reference run with one job, shared by the tests that compare against it.
class ExperimentRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<testing::TempDir>();
    instances_ = tiny_instances();
    reference_ = dir_->path() / "reference.jsonl";
    summary_ = run_experiment(instances_, reference_, run_options(1));
  }
  static void TearDownTestSuite() { dir_.reset(); }

  static inline std::unique_ptr<testing::TempDir> dir_;
  static inline std::vector<Instance> instances_;
  static inline std::filesystem::path reference_;
  static inline RunSummary summary_;
  testing::TempDir scratch_;
};

TEST_F(ExperimentRun, WritesOneSelfContainedLinePerInstance) {
  EXPECT_EQ(summary_.progress.total, 4u);
  EXPECT_EQ(summary_.progress.planned, 4u);
  EXPECT_EQ(summary_.progress.already_done, 0u);
  const ResultsContents contents = read_results_file(reference_);
  ASSERT_EQ(contents.lines.size(), 4u);
  std::set<std::string> written;
  std::size_t successes = 0;
  for (const ResultsLine& line : contents.lines) {
    const ExperimentRecord& r = line.record;
    written.insert(r.instance.key());
    successes += r.success;
    EXPECT_EQ(r.timeout_s, 30.0);
    EXPECT_FALSE(r.timeout);
    EXPECT_TRUE(r.start_in_graph);
    EXPECT_EQ(r.start_structures, 3);
    EXPECT_GT(r.planning_time_s, 0.0);
    EXPECT_GT(r.planning_cpu_s, 0.0);
    EXPECT_LT(r.planning_cpu_s, 2.0 * r.planning_time_s + 0.1);  // one thread per instance here
    EXPECT_GT(r.tcsa_nodes, 0u);
    EXPECT_EQ(r.instance.target.shape.size(), 3u);
    if (r.success) {
      EXPECT_GT(r.cost, 0.0);
      EXPECT_GE(r.n_plan_stack, 1);
    }
  }
  const std::vector<std::string> expected = keys(instances_);
  EXPECT_EQ(written, std::set<std::string>(expected.begin(), expected.end()));
  EXPECT_EQ(summary_.progress.successes, successes);
}

TEST_F(ExperimentRun, JobsDoNotChangeTheLines) {
  const auto path = scratch_.path() / "three_jobs.jsonl";
  const RunSummary summary = run_experiment(instances_, path, run_options(3));
  EXPECT_EQ(summary.progress.planned, 4u);
  EXPECT_EQ(comparable_lines(path), comparable_lines(reference_));
}

TEST_F(ExperimentRun, ResumeSkipsDoneInstancesAndSurvivesATruncatedLastLine) {
  // A run killed while writing its third line.
  const std::string text = testing::file_text(reference_);
  const std::size_t second_end = text.find('\n', text.find('\n') + 1) + 1;
  const auto path = scratch_.path() / "killed.jsonl";
  std::ofstream(path, std::ios::binary) << text.substr(0, second_end + 150);
  std::vector<RunProgress> reports;
  RunOptions options = run_options(2);
  options.on_progress = [&](const RunProgress& p) { reports.push_back(p); };
  const RunSummary summary = run_experiment(instances_, path, options);
  EXPECT_EQ(summary.dropped_line, 3u);
  EXPECT_EQ(summary.progress.already_done, 2u);
  EXPECT_EQ(summary.progress.planned, 2u);
  EXPECT_EQ(comparable_lines(path), comparable_lines(reference_));
  EXPECT_EQ(testing::file_text(path).substr(0, second_end), text.substr(0, second_end));  // what was there is kept
  ASSERT_EQ(reports.size(), 3u);  // before planning, then after each instance
  EXPECT_EQ(reports.front().planned, 0u);
  EXPECT_EQ(reports.back().planned, 2u);
  EXPECT_EQ(reports.back().total, 4u);
}

TEST_F(ExperimentRun, ARerunOfAFinishedFilePlansNothing) {
  const auto path = scratch_.path() / "done.jsonl";
  std::filesystem::copy_file(reference_, path);
  const RunSummary summary = run_experiment(instances_, path, run_options(2));
  EXPECT_EQ(summary.progress.planned, 0u);
  EXPECT_EQ(summary.progress.already_done, 4u);
  EXPECT_EQ(testing::file_text(path), testing::file_text(reference_));
}

TEST_F(ExperimentRun, ResumeRefusesAnotherTimeLimit) {
  const auto path = scratch_.path() / "other_limit.jsonl";
  std::filesystem::copy_file(reference_, path);
  try {
    run_experiment(instances_, path, run_options(1, 31.0));
    FAIL() << "results of another time limit were mixed in";
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr(path.string() + ":1"));
    EXPECT_THAT(e.what(), HasSubstr("--timeout"));
  }
  EXPECT_EQ(testing::file_text(path), testing::file_text(reference_));
}

TEST_F(ExperimentRun, ResumeRefusesAnotherInstanceUnderTheSameKey) {
  const ResultsContents contents = read_results_file(reference_);
  ExperimentRecord changed = contents.lines[1].record;
  changed.instance.start.cubes[0].pose.position.x() += 1e-4;
  const auto path = scratch_.path() / "changed.jsonl";
  std::ofstream(path) << to_json(changed).dump() << "\n";
  try {
    run_experiment(instances_, path, run_options(1));
    FAIL() << "another instance under the same key was accepted";
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr("another instance"));
  }
}

TEST(PlanInstance, TheTimeLimitCoversTellingWhetherTheStartIsANode) {
  // The 8x8 checkerboard's graph takes minutes and tens of GB to build; a start with a pair in
  // it needs the graph to tell whether it is a node, and that too must stop at the time limit.
  const double r = kDefaultCubeRadius;
  Instance instance;
  instance.point = {0, "n=64", {64, 32, 100.0, 100.0, "", ""}};
  instance.target = {named_shape("8x8", Colouring::kCheckerboard).shape, "8x8"};
  instance.start.workspace = {100 * r, 100 * r};
  instance.start.cube_radius = r;
  instance.start.cubes = testing::place_shape(testing::shape_from_rows({"RB"}), Pose2{Vec2(5 * r, 5 * r), 0.0}, r);
  for (int k = 0; k < 62; ++k) {
    const Vec2 at((5 + 5 * (k % 16)) * r, (15 + 5 * (k / 16)) * r);
    instance.start.cubes.push_back({k % 2 == 0 ? CubeType::kRed : CubeType::kBlue, Pose2{at, 0.0}, std::nullopt});
  }
  PlanningSettings settings;
  settings.timeout_s = 0.0;
  const ExperimentRecord record = plan_instance(instance, settings);
  EXPECT_EQ(record.start_structures, 63);
  EXPECT_FALSE(record.success);
  EXPECT_TRUE(record.timeout);
}

TEST(PlanInstance, AStartOutsideTheGraphIsCountedApart) {
  // Target: a column red, blue, red. The start holds two red cubes joined north-south, which
  // no two-cut of the target leaves.
  const double r = kDefaultCubeRadius;
  Instance instance;
  instance.point = {0, "n=3", {3, 2, 20.0, 20.0, "", ""}};
  instance.target = {testing::shape_from_rows({"R", "B", "R"}), "column"};
  instance.start.workspace = {20 * r, 20 * r};
  instance.start.cube_radius = r;
  instance.start.cubes = testing::place_shape(testing::shape_from_rows({"R", "R"}), Pose2{Vec2(5 * r, 5 * r), 0.0}, r);
  instance.start.cubes.push_back({CubeType::kBlue, Pose2{Vec2(14 * r, 14 * r), 0.0}, std::nullopt});
  PlanningSettings settings;
  settings.timeout_s = 30.0;
  const ExperimentRecord record = plan_instance(instance, settings);
  EXPECT_FALSE(record.start_in_graph);
  EXPECT_EQ(record.start_structures, 2);
  EXPECT_FALSE(record.success);
  EXPECT_FALSE(record.timeout);
  EXPECT_FALSE(record.failure.empty());
}

// A successful plan is checked by replaying it from its start, and from moved starts as asked;
// the replays are deterministic, so the record is the same on one thread or two.
TEST(PlanInstance, ReplaysTheSuccessfulPlanFromItsStartAndFromMovedStarts) {
  const Instance instance = tiny_instances().front();
  PlanningSettings settings;
  settings.timeout_s = 30.0;
  settings.open_loop_perturbations_rc = {0.05, 0.5};
  settings.open_loop_replays = 4;
  settings.lookahead_jobs = 1;
  const ExperimentRecord one = plan_instance(instance, settings);
  ASSERT_TRUE(one.success) << one.failure;
  ASSERT_TRUE(one.replay.has_value());
  EXPECT_TRUE(one.replay->exact);
  EXPECT_TRUE(one.replay->assembled);
  ASSERT_EQ(one.open_loop.size(), 2u);
  EXPECT_EQ(one.open_loop[0].perturbation_rc, 0.05);
  EXPECT_EQ(one.open_loop[1].perturbation_rc, 0.5);
  for (const OpenLoopReplays& o : one.open_loop) {
    EXPECT_EQ(o.replays, 4);
    EXPECT_LE(o.assembled, 4);
  }
  settings.lookahead_jobs = 2;
  const ExperimentRecord two = plan_instance(instance, settings);
  EXPECT_EQ(two.open_loop, one.open_loop);
  EXPECT_EQ(two.replay, one.replay);
}

}  // namespace
}  // namespace mmc::planner
