// The local planner on hand-made scenarios. Successes are checked against the simulator's own
// connection state in the final configuration, not against the planner's claim.

#include "planner/local_planner.hpp"

#include <gtest/gtest.h>

#include "core/structures.hpp"
#include "sim/simulator.hpp"
#include "tests/support/shapes.hpp"

namespace mmc::planner {
namespace {

using testing::shape_from_rows;

constexpr double kR = 0.0005;

// A 50 × 50 r_C workspace with the given shapes placed (positions in r_C), field at 0.
Configuration scene(const std::vector<std::pair<Polyomino, Vec2>>& parts, double size = 50.0) {
  return testing::scene_of(parts, size, size, kR);
}

bool connected_in(const Configuration& final_state, const LocalRequest& r) {
  const sim::Simulator reloaded(final_state);
  const Connection want = r.cube_a < r.cube_b ? Connection{r.cube_a, r.face_a, r.cube_b}
                                              : Connection{r.cube_b, r.face_b, r.cube_a};
  for (const Connection& c : reloaded.connections()) {
    if (c == want) return true;
  }
  return false;
}

void expect_joined(const Configuration& start, const LocalRequest& r) {
  const LocalPlan plan = plan_local(start, r);
  ASSERT_TRUE(plan.success()) << plan.failure_reason();
  EXPECT_TRUE(connected_in(plan.final_state, r));
  EXPECT_GT(plan.cost, 0.0);
  EXPECT_NEAR(plan.cost, total_cost(plan.motions), 1e-12);
  EXPECT_EQ(plan.final_state.cubes.size(), start.cubes.size());
}

const Polyomino kRed = Polyomino::single(CubeType::kRed);
const Polyomino kBlue = Polyomino::single(CubeType::kBlue);

TEST(LocalPlanner, JoinsRedAndBlueTenRadiiApartEastWestInBothOrders) {
  const Configuration start = scene({{kRed, {16, 25}}, {kBlue, {26, 25}}});
  expect_joined(start, {0, Face::kEast, 1, Face::kWest});
  expect_joined(start, {1, Face::kWest, 0, Face::kEast});
}

TEST(LocalPlanner, JoinsTwoCubesNorthSouthSlidingInFromEitherSide) {
  const Configuration start = scene({{kRed, {18, 30}}, {kBlue, {28, 22}}});
  for (const SlideIn side : {SlideIn::kFromWest, SlideIn::kFromEast}) {
    LocalRequest r{0, Face::kSouth, 1, Face::kNorth, side};
    const LocalPlan plan = plan_local(start, r);
    ASSERT_TRUE(plan.success()) << to_string(side) << ": " << plan.failure_reason();
    EXPECT_EQ(plan.slide_in, side);
    EXPECT_TRUE(connected_in(plan.final_state, r));
  }
}

TEST(LocalPlanner, JoinsADominoToAnLTrominoSlidingPastItsCorner) {
  // The L's free north face of (1,0) sits in a corner: (0,1) blocks the way from the west, so
  // the domino must slide in from the east.
  const Polyomino l = shape_from_rows({"R.", "BR"});
  const Polyomino domino = shape_from_rows({"BR"});
  const Configuration start = scene({{l, {15, 15}}, {domino, {30, 32}}});
  // Cubes: L is 0..2 in canonical order (0,0)B (0,1)R (1,0)R; the domino 3 (B) and 4 (R).
  const LocalRequest r{3, Face::kSouth, 2, Face::kNorth};
  const JoinCheck check = check_join(domino, {{0, 0}, Face::kSouth}, l, {{1, 0}, Face::kNorth});
  ASSERT_EQ(check.slide_ins, (std::vector<SlideIn>{SlideIn::kFromEast, SlideIn::kAlongTheWalk}));
  const LocalPlan plan = plan_local(start, r);
  ASSERT_TRUE(plan.success()) << plan.failure_reason();
  EXPECT_NE(plan.slide_in, SlideIn::kFromWest);
  EXPECT_TRUE(connected_in(plan.final_state, r));
  EXPECT_EQ(sim::Simulator(plan.final_state).structures().size(), 1u);
}

TEST(LocalPlanner, ASlideInPastOtherCellsAimsWideEnoughNotToSnapOnTheWay) {
  // The domino's west cell under the middle of a row of three: either way in passes other cells
  // level with the join. At the usual offset the first pair to come level snaps.
  const Polyomino domino = shape_from_rows({"RB"});
  const Polyomino row = shape_from_rows({"BRB"});
  const Configuration start = scene({{domino, {15, 15}}, {row, {30, 32}}});
  const LocalRequest r{0, Face::kNorth, 3, Face::kSouth};
  LocalPlannerOptions narrow;
  narrow.passing_offset = narrow.offset;
  EXPECT_EQ(plan_local(start, r, narrow).outcome, LocalOutcome::kConnectedElsewhere);
  const LocalPlan plan = plan_local(start, r);
  ASSERT_TRUE(plan.success()) << plan.failure_reason();
  EXPECT_TRUE(connected_in(plan.final_state, r));
  EXPECT_EQ(sim::Simulator(plan.final_state).structures().size(), 1u);
}

TEST(LocalPlanner, ComesInAlongThePairsWalkWhereSlidingInLevelSnapsOntoAnotherCell) {
  // A row of three onto the top of an L-shaped tetromino, the row's middle on the L's top
  // cube. Level with the join from the east, the row's west cube passes over the top cube and
  // snaps there; along the pair's diagonal walk it comes down from the north-west.
  const Polyomino row = shape_from_rows({"RBR"});
  const Polyomino l = shape_from_rows({"..R", "BRB"});
  const Configuration start = scene({{row, {14, 30}}, {l, {24, 16}}});
  const std::vector<Structure> parts = find_structures(start);
  ASSERT_EQ(parts.size(), 2u);
  const LocalRequest r{parts[0].cube_at({1, 0}), Face::kSouth, parts[1].cube_at({2, 1}), Face::kNorth};
  LocalRequest level = r;
  level.slide_in = SlideIn::kFromEast;
  EXPECT_EQ(plan_local(start, level).outcome, LocalOutcome::kConnectedElsewhere);
  const LocalPlan plan = plan_local(start, r);
  ASSERT_TRUE(plan.success()) << plan.failure_reason();
  EXPECT_EQ(plan.slide_in, SlideIn::kAlongTheWalk);
  EXPECT_TRUE(connected_in(plan.final_state, r));
  EXPECT_EQ(sim::Simulator(plan.final_state).structures().size(), 1u);
}

void expect_impossible(const Configuration& start, const LocalRequest& r, JoinFailure why) {
  const LocalPlan plan = plan_local(start, r);
  EXPECT_EQ(plan.outcome, LocalOutcome::kImpossible) << plan.failure_reason();
  EXPECT_EQ(plan.join_failure, why) << plan.failure_reason();
  EXPECT_EQ(plan.stats.sim_steps, 0);
  EXPECT_TRUE(plan.motions.empty());
  EXPECT_EQ(plan.final_state, start);
}

TEST(LocalPlanner, GridCheckFailuresAreReportedWithoutSimulating) {
  // Occupied face: the red cube's east face holds its blue partner.
  expect_impossible(scene({{shape_from_rows({"RB"}), {10, 10}}, {kBlue, {30, 30}}}),
                    {0, Face::kEast, 2, Face::kWest}, JoinFailure::kFaceNotFree);
  // Overlap: the domino's east cube north of the L's (1,0) would put its west cube on (0,1).
  expect_impossible(scene({{shape_from_rows({"R.", "BR"}), {10, 10}}, {shape_from_rows({"BR"}), {30, 30}}}),
                    {4, Face::kSouth, 2, Face::kNorth}, JoinFailure::kOverlap);
  // Invalid result: two red cubes side by side.
  expect_impossible(scene({{kRed, {10, 10}}, {kRed, {30, 30}}}), {0, Face::kEast, 1, Face::kWest},
                    JoinFailure::kInvalidResult);
  // Cave: the U's middle north face sits between its arms.
  expect_impossible(scene({{shape_from_rows({"B.B", "RBR"}), {10, 10}}, {kRed, {30, 30}}}),
                    {5, Face::kSouth, 2, Face::kNorth}, JoinFailure::kCave);
  // Blocked slide-in: arms on both sides (not a cave: only one is next to the face).
  expect_impossible(scene({{shape_from_rows({"B..R", "RBRB"}), {10, 10}}, {shape_from_rows({"RB"}), {30, 30}}}),
                    {6, Face::kSouth, 2, Face::kNorth}, JoinFailure::kNoSlideIn);
}

TEST(LocalPlanner, BadRequestsFailCleanly) {
  const Configuration start = scene({{shape_from_rows({"RB"}), {10, 10}}, {kRed, {30, 30}}});
  EXPECT_EQ(plan_local(start, {0, Face::kEast, 7, Face::kWest}).outcome, LocalOutcome::kBadRequest);
  EXPECT_EQ(plan_local(start, {0, Face::kNorth, 1, Face::kSouth}).outcome, LocalOutcome::kBadRequest);
  // Already joined as asked: nothing to do.
  const LocalPlan done = plan_local(start, {0, Face::kEast, 1, Face::kWest});
  EXPECT_TRUE(done.success());
  EXPECT_TRUE(done.motions.empty());
}

TEST(LocalPlanner, PairsInACornerConnectOrAreStuckButNeverOverrunTheBudget) {
  const std::vector<Configuration> starts = {
      scene({{kRed, {1.5, 1.5}}, {kBlue, {1.5, 12}}}),      // A in the south-west corner
      scene({{kRed, {48.5, 48.5}}, {kBlue, {40, 48.5}}}),   // A in the north-east corner
      scene({{kRed, {25, 1.2}}, {kBlue, {35, 1.2}}}),       // both against the south wall
  };
  for (const Configuration& start : starts) {
    for (const LocalRequest& r : {LocalRequest{0, Face::kEast, 1, Face::kWest}, LocalRequest{0, Face::kNorth, 1, Face::kSouth}}) {
      const LocalPlan plan = plan_local(start, r);
      EXPECT_TRUE(plan.success() || plan.outcome == LocalOutcome::kStuck) << plan.failure_reason();
      const double budget = LocalPlannerOptions{}.budget_factor * (start.workspace.width + start.workspace.height);
      EXPECT_LE(plan.stats.distance_walked, budget + 0.1 * budget);
      if (plan.success()) {
        EXPECT_TRUE(connected_in(plan.final_state, r));
      }
    }
  }
}

TEST(LocalPlanner, SameInputSamePlanWithAndWithoutThreads) {
  const Configuration start = scene({{shape_from_rows({"R.", "BR"}), {14, 20}}, {kBlue, {30, 26}}});
  const LocalRequest r{2, Face::kEast, 3, Face::kWest};
  LocalPlannerOptions threaded;
  threaded.parallel = true;
  LocalPlannerOptions serial;
  serial.parallel = false;
  const LocalPlan a = plan_local(start, r, threaded);
  const LocalPlan b = plan_local(start, r, threaded);
  const LocalPlan c = plan_local(start, r, serial);
  for (const LocalPlan* p : {&b, &c}) {
    EXPECT_EQ(p->outcome, a.outcome);
    EXPECT_EQ(p->motions, a.motions);
    EXPECT_EQ(p->cost, a.cost);
    EXPECT_EQ(p->final_state, a.final_state);
    EXPECT_EQ(p->stats.sim_steps, a.stats.sim_steps);
  }
}

TEST(LocalPlanner, FilterStopsThePlanWhenTheWorkspaceIsRejected) {
  const Configuration start = scene({{kRed, {16, 25}}, {kBlue, {26, 25}}});
  int calls = 0;
  const LocalPlan plan = plan_local(start, {0, Face::kEast, 1, Face::kWest}, {}, {}, [&](const PolyominoMultiset& m) {
    ++calls;
    return m.total() == 2;  // only "two single cubes" is acceptable: the join itself is rejected
  });
  EXPECT_EQ(plan.outcome, LocalOutcome::kRejected);
  EXPECT_GT(calls, 1);
  EXPECT_EQ(sim::Simulator(plan.final_state).structures().size(), 1u);
}

}  // namespace
}  // namespace mmc::planner
