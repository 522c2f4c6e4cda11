// The simulated table's emulated hand: the cubes it is asked to pull apart end alone, out of
// magnet reach of every other cube and inside the walls, and stay apart.

#include <sstream>

#include <gtest/gtest.h>

#include "core/structures.hpp"
#include "sim/sim_params.hpp"
#include "tools/lab/sim_node/simulated_table.hpp"

namespace mmc::sim_node {
namespace {

TEST(SimulatedTable, TheHandPutsEachNamedCubeDownAloneAndTheTableGoesOn) {
  constexpr double r = 0.001;
  Configuration start;
  start.workspace = {0.03, 0.03};
  start.cube_radius = r;
  // An L of three (cubes 0-2) and a lone cube (3) within magnet reach of nothing.
  start.cubes = {{CubeType::kRed, {{0.010, 0.010}, 0.0}, std::nullopt},
                 {CubeType::kBlue, {{0.012, 0.010}, 0.0}, std::nullopt},
                 {CubeType::kRed, {{0.012, 0.012}, 0.0}, std::nullopt},
                 {CubeType::kBlue, {{0.025, 0.025}, 0.0}, std::nullopt}};
  const sim::SimParams params;
  std::ostringstream log;
  SimulatedTable table(start, params, {}, log);
  table.advance_to(0.5);
  ASSERT_EQ(table.structures().size(), 2u);

  const Configuration before = table.snapshot();
  table.pull_apart({1, 2});
  EXPECT_EQ(table.hand_separations(), 1);
  EXPECT_NEAR(table.time(), 0.5, params.time_step);  // the table's time goes on across the reload
  const Configuration after = table.snapshot();
  const double reach = params.magnet.critical_distance * r;
  for (const int moved : {1, 2}) {
    const Vec2 p = after.cubes[static_cast<std::size_t>(moved)].pose.position;
    for (std::size_t other = 0; other < after.cubes.size(); ++other) {
      if (static_cast<int>(other) == moved) continue;
      EXPECT_GT((after.cubes[other].pose.position - p).norm(), reach) << "cube " << moved << " and " << other;
    }
    EXPECT_GE(p.x(), 2 * r);
    EXPECT_LE(p.x(), start.workspace.width - 2 * r);
    EXPECT_GE(p.y(), 2 * r);
    EXPECT_LE(p.y(), start.workspace.height - 2 * r);
  }
  for (const std::size_t kept : {0u, 3u}) EXPECT_EQ(after.cubes[kept].pose, before.cubes[kept].pose);  // not named
  table.advance_to(3.0);
  EXPECT_EQ(table.structures().size(), 4u);  // four lone cubes, and they stay so
  EXPECT_NE(log.str().find("pulled 2 cubes apart"), std::string::npos) << log.str();
}

TEST(SimulatedTable, TheHandMovesWholeStructuresApartWithTheirBondsKept) {
  constexpr double r = 0.001;
  Configuration start;
  start.workspace = {0.03, 0.03};
  start.cube_radius = r;
  // Two R-over-B columns side by side, 1.5 cube widths apart: red beside red repels, so they
  // stay two structures, but too close for a plan to bring either anywhere.
  start.cubes = {{CubeType::kRed, {{0.012, 0.014}, 0.0}, std::nullopt},
                 {CubeType::kBlue, {{0.012, 0.012}, 0.0}, std::nullopt},
                 {CubeType::kRed, {{0.015, 0.014}, 0.0}, std::nullopt},
                 {CubeType::kBlue, {{0.015, 0.012}, 0.0}, std::nullopt}};
  const sim::SimParams params;
  std::ostringstream log;
  SimulatedTable table(start, params, {}, log);
  table.advance_to(0.5);
  const PolyominoMultiset shapes = shapes_of(table.structures());
  ASSERT_EQ(table.structures().size(), 2u);

  table.pull_apart({0, 1, 2, 3}, true);
  table.advance_to(3.0);
  EXPECT_EQ(shapes_of(table.structures()), shapes);  // the same two columns...
  const Configuration after = table.snapshot();
  const double reach = params.magnet.critical_distance * r;
  for (const std::size_t a : {0u, 1u}) {
    for (const std::size_t b : {2u, 3u}) {  // ...out of each other's reach
      EXPECT_GT((after.cubes[a].pose.position - after.cubes[b].pose.position).norm(), reach) << a << " and " << b;
    }
  }
  EXPECT_NE(log.str().find("moved 2 structures apart"), std::string::npos) << log.str();
}

TEST(SimulatedTable, StructuresAlreadyApartAreSetDownAnewNearerTheMiddle) {
  constexpr double r = 0.001;
  Configuration start;
  start.workspace = {0.04, 0.04};
  start.cube_radius = r;
  // A domino by the west wall and a lone cube by the east wall, far out of each other's reach:
  // the nearest free place of each is where it is, which would change nothing.
  start.cubes = {{CubeType::kRed, {{0.003, 0.020}, 0.0}, std::nullopt},
                 {CubeType::kBlue, {{0.005, 0.020}, 0.0}, std::nullopt},
                 {CubeType::kRed, {{0.037, 0.020}, 0.0}, std::nullopt}};
  const sim::SimParams params;
  std::ostringstream log;
  SimulatedTable table(start, params, {}, log);
  table.advance_to(0.5);
  const PolyominoMultiset shapes = shapes_of(table.structures());
  const Configuration before = table.snapshot();
  table.pull_apart({0, 2}, true);
  table.advance_to(3.0);
  EXPECT_EQ(shapes_of(table.structures()), shapes);
  const Configuration after = table.snapshot();
  const Vec2 middle{0.02, 0.02};
  for (const std::size_t i : {0u, 1u, 2u}) {
    const Vec2 was = before.cubes[i].pose.position;
    const Vec2 is = after.cubes[i].pose.position;
    EXPECT_GE((is - was).norm(), 3.9 * r) << "cube " << i;
    EXPECT_LT((is - middle).norm(), (was - middle).norm()) << "cube " << i;
  }
  const double reach = params.magnet.critical_distance * r;
  for (const std::size_t a : {0u, 1u}) EXPECT_GT((after.cubes[a].pose.position - after.cubes[2].pose.position).norm(), reach);
}

}  // namespace
}  // namespace mmc::sim_node
