// The planner of a recorded run planned again (tools/analysis/rerun/planner_rerun.hpp, mmc replay
// --rerun planner): a log written here as mmcd writes one — the held field, the tracked state
// and the plan made from it — plans again to the same plan; a changed plan, a retry's strategy
// and a state the log lacks are each reported.

#include <filesystem>
#include <fstream>
#include <functional>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <mmc/field_cmd_t.hpp>
#include <mmc/plan_t.hpp>
#include <mmc/workspace_state_t.hpp>
#include <nlohmann/json.hpp>

#include "core/file_format.hpp"
#include "core/json_io.hpp"
#include "core/structures.hpp"
#include "planner/global_planner.hpp"
#include "tests/lab/test_lab.hpp"
#include "tests/support/mmc_command.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/analysis/rerun/planner_rerun.hpp"
#include "tools/lab/config/lab_bundle.hpp"
#include "tools/lab/daemon/plan_message.hpp"
#include "tools/lab/lcm_bridge/convert.hpp"
#include "tools/lab/lcm_log/event_log.hpp"

namespace mmc::rerun {
namespace {

using ::testing::HasSubstr;

// A recorded run of the test lab: a red and a blue cube apart, a domino asked for on the command
// line, and the plans made for it from state 7 (each as mmcd publishes it; `change` edits them).
struct RecordedRun {
  testing::TempDir dir;
  std::filesystem::path lab_file;
  std::filesystem::path log;
  lab::LabConfig lab;
  Target domino{Polyomino({{{0, 0}, CubeType::kRed}, {{1, 0}, CubeType::kBlue}}), "domino"};

  explicit RecordedRun(int plans = 1, const std::function<void(plan_t&)>& change = {}) {
    lab_file = testing::write_test_lab(dir.path(), {});
    lab = lab::read_lab_config(lab_file);
    Configuration start;
    start.workspace = lab.workspace();
    start.cube_radius = lab.cube_radius();
    start.field = {0.4, Elevation::kNeutral};
    start.cubes = {{CubeType::kRed, {{0.007, 0.009}, 0.4}, std::nullopt}, {CubeType::kBlue, {{0.016, 0.011}, 0.4}, std::nullopt}};
    log = dir.path() / "lab.lcm";
    lcm_log::EventLogWriter writer(log);
    field_cmd_t field{};
    field.utime = 1;
    field.azimuth = 0.4;
    field.elevation = lcm_bridge::to_lcm(Elevation::kNeutral);
    writer.write_message(field.utime, "MMC_FIELD_CMD", field);
    writer.write_message(2, "MMC_STATE", lcm_bridge::to_lcm(start, find_structures(start), {2, 7}));
    planner::GlobalPlannerOptions options;
    options.strategy = lab.planner.strategy;
    options.timeout_s = lab.planner.timeout_s;
    options.jobs = lab.planner.jobs;
    options.local = lab.planner.local;
    planner::GlobalPlan plan = planner::plan_global(start, domino.shape, options, lab.sim_params);
    for (int k = 0; k < plans; ++k) {
      plan_t m = mmcd::to_lcm({plan, -1, 7}, {3 + k, k});
      if (change) change(m);
      writer.write_message(m.utime, "MMC_PLAN", m);
    }
  }
};

TEST(PlannerRerun, ARecordedPlanPlansAgainToTheSamePlan) {
  const RecordedRun run;
  const RecordedPlans recorded = recorded_plans(run.log, run.lab, run.domino);
  ASSERT_EQ(recorded.plans.size(), 1u);
  EXPECT_TRUE(recorded.skipped.empty());
  EXPECT_TRUE(recorded.plans[0].success);
  EXPECT_EQ(recorded.plans[0].start.field.azimuth, 0.4);
  const PlanComparison c = rerun_plan(recorded.plans[0], run.lab);
  EXPECT_TRUE(c.same());
  EXPECT_GT(c.recorded_motions, 2);
  EXPECT_EQ(c.rerun_motions, c.recorded_motions);
  EXPECT_EQ(c.rerun_cost, c.recorded_cost);
  EXPECT_EQ(to_json(c).at("same"), true);
}

TEST(PlannerRerun, AChangedMotionIsFoundWhereItIs) {
  const RecordedRun run(1, [](plan_t& m) { m.motions[2] = lcm_bridge::to_lcm(Motion{Wait{12.345}}); });
  const RecordedPlans recorded = recorded_plans(run.log, run.lab, run.domino);
  ASSERT_EQ(recorded.plans.size(), 1u);
  const PlanComparison c = rerun_plan(recorded.plans[0], run.lab);
  EXPECT_FALSE(c.same());
  EXPECT_EQ(c.first_difference, 2);
}

// mmcd plans again from the same state with the other strategies after a plan fails.
TEST(PlannerRerun, PlansAfterAFailureFromTheSameStateAreItsRetries) {
  const RecordedRun run(3, [](plan_t& m) {
    m.success = false;
    m.failure = "time limit";
  });
  const RecordedPlans recorded = recorded_plans(run.log, run.lab, run.domino);
  ASSERT_EQ(recorded.plans.size(), 3u);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(recorded.plans[k].attempt, k);
  const PlanComparison retry = rerun_plan(recorded.plans[1], run.lab);
  EXPECT_EQ(retry.strategy, "grow-largest");
  EXPECT_EQ(retry.recorded_failure, "time limit");
  EXPECT_TRUE(retry.rerun_success);
  EXPECT_FALSE(retry.same());
}

TEST(PlannerRerun, APlanWhoseStateOrGoalIsMissingIsSkippedWithWhy) {
  const RecordedRun run(1, [](plan_t& m) { m.state_seq = 99; });
  const RecordedPlans recorded = recorded_plans(run.log, run.lab, run.domino);
  EXPECT_TRUE(recorded.plans.empty());
  ASSERT_EQ(recorded.skipped.size(), 1u);
  EXPECT_THAT(recorded.skipped[0], HasSubstr("state 99 is not in the log"));
  const RecordedRun lacks_goal;
  const RecordedPlans without = recorded_plans(lacks_goal.log, lacks_goal.lab, std::nullopt);
  ASSERT_EQ(without.skipped.size(), 1u);
  EXPECT_THAT(without.skipped[0], HasSubstr("--goal"));
}

// As a user runs it on a record folder: the lab and goal from config/ beside the log.
TEST(MmcReplayRerun, ExitsZeroWhenEveryPlanIsTheSameOneWhenOneDiffersAndTwoForBadInput) {
  const RecordedRun same;
  const auto config = same.dir.path() / "config";
  lab::copy_lab_bundle(same.lab_file, config);  // as mmcd --record does
  write_json_document(config / "goal.json", formats::kTarget, to_json(same.domino));
  const auto out = same.dir.path() / "rerun.jsonl";
  const auto ok = testing::run_mmc({"replay", same.log.string(), "--rerun", "planner", "--out", out.string()});
  EXPECT_EQ(ok.exit_code, 0) << ok.out << ok.err;
  EXPECT_THAT(ok.out, HasSubstr("1 plans planned again: 1 the same, 0 different; 0 skipped"));
  std::ifstream lines(out);
  std::string line;
  ASSERT_TRUE(std::getline(lines, line));
  EXPECT_EQ(nlohmann::json::parse(line).at("same"), true);
  EXPECT_FALSE(std::getline(lines, line));

  const RecordedRun changed(1, [](plan_t& m) { m.motions[1] = lcm_bridge::to_lcm(Motion{Wait{12.345}}); });
  const auto goal = changed.dir.path() / "domino.json";
  write_json_document(goal, formats::kTarget, to_json(changed.domino));
  const auto differs = testing::run_mmc(
      {"replay", changed.log.string(), "--rerun", "planner", "--config", changed.lab_file.string(), "--goal", goal.string()});
  EXPECT_EQ(differs.exit_code, 1) << differs.out << differs.err;
  EXPECT_THAT(differs.out, HasSubstr("DIFFERS"));
  EXPECT_THAT(differs.out, HasSubstr("first different motion 1"));

  const auto no_lab = testing::run_mmc({"replay", changed.log.string(), "--rerun", "planner"});
  EXPECT_EQ(no_lab.exit_code, 2);
  EXPECT_THAT(no_lab.err, HasSubstr("no --config"));
  const auto bad_part = testing::run_mmc({"replay", changed.log.string(), "--rerun", "camera"});
  EXPECT_EQ(bad_part.exit_code, 2);
  EXPECT_THAT(bad_part.err, HasSubstr("unknown part \"camera\""));
}

}  // namespace
}  // namespace mmc::rerun
