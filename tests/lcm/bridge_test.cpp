// Conversions between LCM messages and core types.

#include <gtest/gtest.h>

#include "tests/support/shapes.hpp"
#include "tools/lab/lcm_bridge/convert.hpp"

namespace mmc {
namespace {

TEST(LcmBridge, ConfigurationRoundTripsThroughWorkspaceState) {
  Configuration c;
  c.workspace = {0.05, 0.04};
  c.cube_radius = 0.001;
  c.field = {0.3, Elevation::kNorthUp};
  c.cubes = {{CubeType::kRed, {{0.01, 0.01}, 0.3}, Twist2{{1e-4, 0}, 0.1}},
             {CubeType::kBlue, {{0.01 + 0.002 * std::cos(0.3), 0.01 + 0.002 * std::sin(0.3)}, 0.3},
              Twist2{}}};
  const auto structures = find_structures(c);
  ASSERT_EQ(structures.size(), 1u);
  const workspace_state_t m = lcm_bridge::to_lcm(c, structures, {10, 11});
  EXPECT_EQ(m.seq, 11);
  EXPECT_EQ(m.num_structures, 1);
  EXPECT_EQ(m.structures[0].num_cells, 2);
  EXPECT_EQ(lcm_bridge::configuration_from_lcm(m), c);
  EXPECT_EQ(lcm_bridge::shapes_from_lcm(m), shapes_of(structures));
}

TEST(LcmBridge, TargetAndMotionsRoundTrip) {
  const Target t{testing::shape_from_rows({"RB", ".R"}), "hook"};
  EXPECT_EQ(lcm_bridge::target_from_lcm(lcm_bridge::to_lcm(t, {1, 2})), t);
  for (const Motion& m : std::vector<Motion>{Rotate{0.5}, PivotWalk{-0.2, 3}, Wait{1.5},
                                            SetElevation{Elevation::kSouthUp}}) {
    EXPECT_EQ(lcm_bridge::motion_from_lcm(lcm_bridge::to_lcm(m)), m);
  }
  motion_t bad{};
  bad.kind = 99;
  EXPECT_THROW(lcm_bridge::motion_from_lcm(bad), std::invalid_argument);
}

TEST(LcmBridge, CodesThatNameNothingAreErrorsNotDefaults) {
  for (const CubeType type : {CubeType::kRed, CubeType::kBlue}) {
    EXPECT_EQ(lcm_bridge::cube_type_from_lcm(lcm_bridge::to_lcm(type)), type);
  }
  for (const Elevation e : {Elevation::kNeutral, Elevation::kSouthUp, Elevation::kNorthUp}) {
    EXPECT_EQ(lcm_bridge::elevation_from_lcm(lcm_bridge::to_lcm(e)), e);
  }
  EXPECT_THROW(lcm_bridge::cube_type_from_lcm(7), std::invalid_argument);
  EXPECT_THROW(lcm_bridge::elevation_from_lcm(-3), std::invalid_argument);
  EXPECT_THROW(lcm_bridge::elevation_from_lcm(field_cmd_t::ELEVATION_EXPLICIT), std::invalid_argument);
  // A state or a goal holding such a code is refused whole.
  workspace_state_t state{};
  state.num_cubes = 1;
  state.cubes.resize(1);
  state.cubes[0].type = 5;
  EXPECT_THROW(lcm_bridge::configuration_from_lcm(state), std::invalid_argument);
  goal_t goal = lcm_bridge::to_lcm(Target{testing::shape_from_rows({"RB"}), "pair"}, {1, 2});
  goal.cells[1].type = -1;
  EXPECT_THROW(lcm_bridge::target_from_lcm(goal), std::invalid_argument);
}

// A damaged state's structure can spread its cells far apart; it is refused, not drawn.
TEST(LcmBridge, AStructureWhoseCellsAreNotFaceToFaceIsRefused) {
  Configuration c;
  c.workspace = {0.05, 0.04};
  c.cube_radius = 0.001;
  c.cubes = {{CubeType::kRed, {{0.01, 0.01}, 0.0}, std::nullopt}, {CubeType::kBlue, {{0.01, 0.012}, 0.0}, std::nullopt}};
  workspace_state_t m = lcm_bridge::to_lcm(c, find_structures(c), {1, 1});
  ASSERT_EQ(m.structures.size(), 1u);
  EXPECT_EQ(lcm_bridge::shapes_from_lcm(m).total(), 1);
  m.structures[0].cells[1].x = 1 << 19;
  EXPECT_THROW(lcm_bridge::shapes_from_lcm(m), std::invalid_argument);
}

}  // namespace
}  // namespace mmc
