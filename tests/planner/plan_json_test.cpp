// Plan files: what mmc plan and mmc connect write reads back as the segments that replay.

#include "planner/plan_json.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/json_io.hpp"
#include "planner/instance_generators.hpp"
#include "tests/support/shapes.hpp"

namespace mmc::planner {
namespace {

constexpr double kR = 0.0005;

Configuration scattered(const Polyomino& target, std::uint64_t seed) {
  RandomConfigurationOptions o;
  o.workspace = {30 * kR, 30 * kR};
  o.cube_radius = kR;
  o.allow_contacts = false;
  return random_configuration(target, o, seed);
}

ReplayableFile round_trip(const nlohmann::json& j) {
  const nlohmann::json parsed = nlohmann::json::parse(j.dump());
  return replayable_from_json(JsonReader(parsed, "plan.json"));
}

TEST(PlanJson, AGlobalPlanReadsBackAsItsSegments) {
  const Polyomino target = testing::shape_from_rows({"R.", "BR"});
  const Configuration start = scattered(target, 2);
  const GlobalPlan plan = plan_global(start, target);
  ASSERT_TRUE(plan.success) << plan.failure;
  const ReplayableFile file = round_trip(to_json(plan, start, Strategy::kMinDist, {{0.05 * kR, 10, 9}}));
  EXPECT_TRUE(file.is_plan);
  EXPECT_EQ(file.start, start);
  const std::vector<PlanSegment> segments = plan_segments(plan);
  ASSERT_EQ(file.segments.size(), segments.size());
  for (std::size_t k = 0; k < segments.size(); ++k) {
    EXPECT_EQ(file.segments[k].label, segments[k].label);
    EXPECT_EQ(file.segments[k].motions, segments[k].motions);
    EXPECT_EQ(file.segments[k].expected, segments[k].expected);  // exact: doubles round-trip
  }
}

TEST(PlanJson, AFailedPlanWithASettlingWaitReadsBack) {
  // Two cubes a little apart north-south join while the planner lets the field settle; a time
  // limit too short for any join then fails the plan.
  const Polyomino target = testing::shape_from_rows({"R", "B", "R"});
  Configuration start = testing::empty_workspace(30, 30, kR);
  start.cubes = {{CubeType::kBlue, {{10 * kR, 10 * kR}, 0.0}, std::nullopt},
                 {CubeType::kRed, {{10 * kR, 12.6 * kR}, 0.0}, std::nullopt},
                 {CubeType::kRed, {{20 * kR, 20 * kR}, 0.0}, std::nullopt}};
  GlobalPlannerOptions hurried;
  hurried.timeout_s = 1e-6;
  const GlobalPlan plan = plan_global(start, target, hurried);
  ASSERT_FALSE(plan.success);
  ASSERT_FALSE(plan.settle.empty());
  const ReplayableFile file = round_trip(to_json(plan, start, Strategy::kMinDist));
  ASSERT_EQ(file.segments.size(), 1u);
  EXPECT_EQ(file.segments[0].label, "settling");
  EXPECT_EQ(file.segments[0].motions, plan.settle);
  EXPECT_EQ(file.segments[0].expected, plan.settled_state);
  // A failed plan claiming motions is refused.
  nlohmann::json bad = to_json(plan, start, Strategy::kMinDist);
  bad["motions"] = bad["settle"];
  EXPECT_THROW(round_trip(bad), UserError);
}

TEST(PlanJson, ALocalPlanAndABareMotionsFileReadBack) {
  const Polyomino target = testing::shape_from_rows({"RB"});
  const Configuration start = scattered(target, 3);
  const LocalPlan plan = plan_local(start, {0, Face::kEast, 1, Face::kWest});
  ASSERT_TRUE(plan.success()) << plan.failure_reason();
  const ReplayableFile local = round_trip(to_json(plan, start));
  ASSERT_EQ(local.segments.size(), 1u);
  EXPECT_EQ(local.segments[0].motions, plan.motions);
  EXPECT_EQ(local.segments[0].expected, plan.final_state);
  const ReplayableFile bare = round_trip(mmc::to_json(plan.motions));
  EXPECT_FALSE(bare.is_plan);
  EXPECT_FALSE(bare.start.has_value());
  ASSERT_EQ(bare.segments.size(), 1u);
  EXPECT_FALSE(bare.segments[0].expected.has_value());
}

// What a plan file says of itself does not replay, but a damaged account is refused by name, as
// mmc check refuses it.
void expect_each_refused(const nlohmann::json& plan, const std::vector<std::pair<std::string, nlohmann::json>>& damage) {
  for (const auto& [pointer, value] : damage) {
    nlohmann::json bad = plan;
    bad[nlohmann::json::json_pointer(pointer)] = value;
    try {
      round_trip(bad);
      ADD_FAILURE() << pointer << " = " << value.dump() << " was read";
    } catch (const UserError& e) {
      EXPECT_NE(std::string(e.what()).find(pointer), std::string::npos) << e.what();
    }
  }
}

TEST(PlanJson, APlanWhoseAccountOfItselfIsIllTypedIsRefused) {
  const Polyomino target = testing::shape_from_rows({"RB"});
  const Configuration start = scattered(target, 3);
  const LocalPlan local = plan_local(start, {0, Face::kEast, 1, Face::kWest});
  ASSERT_TRUE(local.success()) << local.failure_reason();
  const nlohmann::json local_file = to_json(local, start);
  EXPECT_NO_THROW(round_trip(local_file));
  expect_each_refused(local_file, {{"/success", "yes"},
                                   {"/failure", 3},
                                   {"/cost", -1.0},
                                   {"/planning_time_s", "fast"},
                                   {"/sim_steps", 1.5},
                                   {"/variants", -2},
                                   {"/distance_walked", nullptr},
                                   {"/slide_in", "sideways"},
                                   {"/toward", 1},
                                   {"/mmc_version", 7}});

  const GlobalPlan global = plan_global(start, target);
  ASSERT_TRUE(global.success) << global.failure;
  const nlohmann::json global_file = to_json(global, start, Strategy::kMinDist, {{0.05 * kR, 10, 9}});
  EXPECT_NO_THROW(round_trip(global_file));
  expect_each_refused(global_file, {{"/success", "yes"},
                                    {"/robust", "no"},
                                    {"/strategy", "nearest"},
                                    {"/planning_cpu_s", -3.0},
                                    {"/n_local", "two"},
                                    {"/tcsa/edges", -1},
                                    {"/local_outcomes/success", "one"},
                                    {"/open_loop/0/replays", -10},
                                    {"/local_plans/0/outcome", false},
                                    {"/local_plans/0/cost", "cheap"}});
}

}  // namespace
}  // namespace mmc::planner
