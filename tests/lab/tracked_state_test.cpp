// What the daemon takes from MMC_STATE: complete states, and when the workspace is at rest.

#include <gtest/gtest.h>

#include "core/structures.hpp"
#include "tools/lab/lcm_bridge/convert.hpp"
#include "tools/lab/daemon/goal.hpp"
#include "tools/lab/daemon/tracked_state.hpp"

namespace mmc {
namespace {

constexpr double kR = 0.001;

Configuration three_cubes() {
  Configuration c;
  c.workspace = {0.03, 0.03};
  c.cube_radius = kR;
  c.field = {0.2, Elevation::kNeutral};
  const Vec2 up = face_direction(Face::kNorth, 0.2);
  c.cubes = {{CubeType::kRed, {{0.01, 0.01}, 0.2}, std::nullopt},
             {CubeType::kBlue, {Vec2(0.01, 0.01) + 2.0 * kR * up, 0.2}, std::nullopt},
             {CubeType::kRed, {{0.02, 0.02}, 0.2}, std::nullopt}};
  return c;
}

workspace_state_t message(const Configuration& c, std::int64_t seq) {
  return lcm_bridge::to_lcm(c, find_structures(c), {seq, seq});
}

TEST(TrackedState, IsCompleteWhenEveryLabCubeIsSeen) {
  const Configuration c = three_cubes();
  workspace_state_t m = message(c, 7);
  const mmcd::TrackedState all = mmcd::tracked_state(m, 3);
  EXPECT_TRUE(all.complete);
  EXPECT_EQ(all.seq, 7);
  EXPECT_EQ(all.config.cubes.size(), 3u);
  EXPECT_EQ(all.shapes, shapes_of(find_structures(c)));
  // A cube only predicted (missed in the latest frame) is tracked but not seen.
  m.cubes[1].misses = 2;
  EXPECT_FALSE(mmcd::tracked_state(m, 3).complete);
  EXPECT_EQ(mmcd::tracked_state(m, 3).tracked, 3);
  // A lab of four cubes: one is missing.
  EXPECT_FALSE(mmcd::tracked_state(message(c, 8), 4).complete);
  // Cubes come in id order whatever the message order.
  m = message(c, 9);
  std::swap(m.cubes[0], m.cubes[2]);
  const std::vector<CubeState> sorted = mmcd::tracked_state(m, 3).config.cubes;
  ASSERT_EQ(sorted.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(sorted[i].type, c.cubes[i].type) << i;
    EXPECT_EQ(sorted[i].pose.position, c.cubes[i].pose.position) << i;
  }
}

TEST(StabilityWatch, NeedsConsecutiveSteadyStatesWithTheSameStructures) {
  Configuration c = three_cubes();
  mmcd::StabilityWatch watch(3, 3, 0.1 * kR);
  EXPECT_FALSE(watch.add(mmcd::tracked_state(message(c, 0), 3)));
  EXPECT_FALSE(watch.add(mmcd::tracked_state(message(c, 1), 3)));
  EXPECT_TRUE(watch.add(mmcd::tracked_state(message(c, 2), 3)));
  // A cube that moves more than the distance starts the count again.
  watch.restart();
  EXPECT_FALSE(watch.add(mmcd::tracked_state(message(c, 3), 3)));
  c.cubes[2].pose.position.x() += 0.15 * kR;
  EXPECT_FALSE(watch.add(mmcd::tracked_state(message(c, 4), 3)));
  EXPECT_NE(watch.waiting_for().find("cubes still move (0.15 r_C"), std::string::npos) << watch.waiting_for();
  EXPECT_FALSE(watch.add(mmcd::tracked_state(message(c, 5), 3)));
  EXPECT_TRUE(watch.add(mmcd::tracked_state(message(c, 6), 3)));
  // New structures start it again too (cube 2 joins cube 0's south face: red–red is fine
  // north–south), and an incomplete state resets it.
  c.cubes[2].pose.position = c.cubes[0].pose.position + 2.0 * kR * face_direction(Face::kSouth, 0.2);
  EXPECT_FALSE(watch.add(mmcd::tracked_state(message(c, 7), 3)));
  EXPECT_EQ(watch.waiting_for(), "the structures keep changing");
  EXPECT_FALSE(watch.add(mmcd::tracked_state(message(c, 8), 3)));
  workspace_state_t missing = message(c, 9);
  missing.cubes.pop_back();
  missing.num_cubes = 2;
  EXPECT_FALSE(watch.add(mmcd::tracked_state(missing, 3)));
  EXPECT_EQ(watch.waiting_for(), "the vision node tracks 2 of 3 cubes");
  EXPECT_FALSE(watch.add(mmcd::tracked_state(message(c, 10), 3)));
}

TEST(Goal, TheLabsCubesMustBeTheTargets) {
  const Polyomino domino({{{0, 0}, CubeType::kBlue}, {{0, 1}, CubeType::kRed}});
  EXPECT_FALSE(mmcd::goal_problem(domino, {CubeType::kRed, CubeType::kBlue}));
  EXPECT_EQ(*mmcd::goal_problem(domino, {CubeType::kRed, CubeType::kRed}),
            "the target needs 1 red and 1 blue cubes, the lab has 2 red and 0 blue");
  EXPECT_TRUE(mmcd::goal_problem(domino, {CubeType::kRed, CubeType::kBlue, CubeType::kBlue}));
}

}  // namespace
}  // namespace mmc
