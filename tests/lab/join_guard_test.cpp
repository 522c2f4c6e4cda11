// The executor's check of a join from the tracked state (tools/lab/daemon/join_guard.hpp): the rest
// of a join is kept only when the model, from where the vision sees the cubes, still joins it;
// otherwise the join is planned again from there. Outcomes are judged by replaying the chosen
// motions from the tracked state, not by the decision's own flags.

#include "tools/lab/daemon/join_guard.hpp"

#include <gtest/gtest.h>

#include "core/structures.hpp"
#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"
#include "tests/support/shapes.hpp"

namespace mmc::mmcd {
namespace {

using testing::empty_workspace;
using testing::place_shape;

constexpr double kR = 0.0005;
const Polyomino kRed = Polyomino::single(CubeType::kRed);
const Polyomino kBlue = Polyomino::single(CubeType::kBlue);

// A red cube at (16, 25) r_C and a blue one at (26, 25), to be joined red east to blue west.
Configuration two_cubes() {
  Configuration c = empty_workspace(50.0, 50.0, kR, 0.0);
  for (const auto& [shape, x] : {std::pair{kRed, 16.0}, std::pair{kBlue, 26.0}}) {
    const auto cubes = place_shape(shape, {Vec2{x, 25.0} * kR, 0.0}, kR);
    c.cubes.insert(c.cubes.end(), cubes.begin(), cubes.end());
  }
  return c;
}

const JoinTask kTask{{0, Face::kEast, 1, Face::kWest},
                     PolyominoMultiset({kRed, kBlue}),
                     PolyominoMultiset({testing::shape_from_rows({"RB"})})};

PolyominoMultiset shapes_after(const Configuration& from, const std::vector<Motion>& motions) {
  sim::Simulator sim(from);
  sim::replay(sim, motions);
  return shapes_of(find_structures(sim.snapshot()));
}

TEST(JoinGuard, KeepsTheRestOfAJoinThatStillJoinsFromTheTrackedState) {
  const Configuration start = two_cubes();
  const planner::LocalPlan plan = planner::plan_local(start, kTask.request);
  ASSERT_TRUE(plan.success()) << plan.failure_reason();
  JoinGuardOptions options;
  options.robustness.replays = 0;  // the model's own prediction only
  const JoinDecision kept = decide_join(start, plan.motions, kTask, options, {}, {});
  EXPECT_FALSE(kept.replanned);
  EXPECT_TRUE(kept.why.empty()) << kept.why;
  EXPECT_EQ(kept.motions, plan.motions);
}

TEST(JoinGuard, PlansAgainWhenTheRestWouldNotJoinFromWhereTheCubesAre) {
  const Configuration planned_for = two_cubes();
  const planner::LocalPlan plan = planner::plan_local(planned_for, kTask.request);
  ASSERT_TRUE(plan.success()) << plan.failure_reason();
  // The vision sees the blue cube 3 r_C north of where the plan has it: the plan's motions
  // walk the red cube past it.
  Configuration tracked = planned_for;
  tracked.cubes[1].pose.position.y() += 3.0 * kR;
  ASSERT_NE(shapes_after(tracked, plan.motions), kTask.after);
  const JoinDecision again = decide_join(tracked, plan.motions, kTask, {}, {}, {});
  EXPECT_TRUE(again.replanned);
  EXPECT_FALSE(again.failed);
  EXPECT_NE(again.why.find("ends with"), std::string::npos) << again.why;
  EXPECT_EQ(shapes_after(tracked, again.motions), kTask.after);
  // A join whose motions are spent is planned again, whatever the state.
  const JoinDecision spent = decide_join(planned_for, {}, kTask, {}, {}, {});
  EXPECT_TRUE(spent.replanned);
  EXPECT_EQ(shapes_after(planned_for, spent.motions), kTask.after);
}

TEST(JoinGuard, AJoinThatCannotBePlannedFromTheTrackedStateSaysWhy) {
  // Both cubes already joined, at other faces: nothing to plan.
  Configuration joined = empty_workspace(50.0, 50.0, kR, 0.0);
  joined.cubes = place_shape(testing::shape_from_rows({"R", "B"}), {Vec2{25.0, 25.0} * kR, 0.0}, kR);
  const JoinDecision none = decide_join(joined, {}, kTask, {}, {}, {});
  ASSERT_TRUE(none.failed);
  EXPECT_FALSE(none.failed->success());
  EXPECT_TRUE(none.motions.empty());
}

}  // namespace
}  // namespace mmc::mmcd
