// Uniform-cost search over macro-actions: its plan is what its motions do, and nothing it could
// have made is cheaper.

#include "planner/exhaustive_search.hpp"

#include <cstdio>

#include <gtest/gtest.h>

#include "core/structures.hpp"
#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"
#include "tests/support/shapes.hpp"

namespace mmc::planner {
namespace {

constexpr double kR = 0.0005;

bool joined(const Configuration& c, const LocalRequest& r) {
  for (const Connection& k : find_connections(c)) {
    if ((k.a == r.cube_a && k.face_a == r.face_a && k.b == r.cube_b) ||
        (k.a == r.cube_b && k.face_a == r.face_b && k.b == r.cube_a)) {
      return true;
    }
  }
  return false;
}

// A red cube 8 r_C west of a blue column: the column pivots about a longer axis, so walking
// closes the gap without a wall.
Configuration cube_and_column() {
  return testing::scene_of({{Polyomino::single(CubeType::kRed), {12, 15}}, {testing::shape_from_rows({"B", "B"}), {20, 15}}},
                           40, 30, kR);
}

TEST(ExhaustiveSearch, ItsPlanReplaysToTheJoinAtTheCostItReports) {
  const Configuration start = cube_and_column();
  const LocalRequest r{0, Face::kEast, 1, Face::kWest};
  ExhaustiveSearchDef def;
  def.macros = walk_and_turn_macros({radians(30)}, {radians(90)});
  def.cap = 9.0;
  const ExhaustiveResult found = exhaustive_search(start, r, def);
  ASSERT_TRUE(found.optimum);
  EXPECT_FALSE(found.gave_up);
  EXPECT_NEAR(total_cost(found.motions), *found.optimum, 1e-12);
  sim::Simulator sim(start);
  sim::execute(sim, found.motions);
  EXPECT_TRUE(joined(sim.snapshot(), r));
}

TEST(ExhaustiveSearch, NoPlanOfItsMacrosBelowItsOptimumJoins) {
  // Every sequence of the macros cheaper than the optimum, tried one by one, ends unjoined.
  const Configuration start = cube_and_column();
  const LocalRequest r{0, Face::kEast, 1, Face::kWest};
  ExhaustiveSearchDef def;
  def.macros = walk_and_turn_macros({radians(30)}, {});
  def.cap = 9.0;
  const ExhaustiveResult found = exhaustive_search(start, r, def);
  ASSERT_TRUE(found.optimum);
  const double per_macro = cost(def.macros[0]);
  const int cheaper = static_cast<int>(std::ceil(*found.optimum / per_macro - 1e-9)) - 1;
  ASSERT_GE(cheaper, 1);
  // All 2^cheaper sign sequences of `cheaper` cycles, and every prefix of them.
  for (int signs = 0; signs < (1 << cheaper); ++signs) {
    sim::Simulator sim(start);
    for (int k = 0; k < cheaper; ++k) {
      sim::execute(sim, {def.macros[(signs >> k) & 1], Wait{def.settle}});
      EXPECT_FALSE(joined(sim.snapshot(), r)) << "signs " << signs << " after " << k + 1 << " cycles";
    }
  }
}

TEST(ExhaustiveSearch, GivesUpAtItsStateLimitAndSaysSo) {
  ExhaustiveSearchDef def;
  def.macros = walk_and_turn_macros({radians(10)}, {radians(90)});
  def.max_expanded = 5;
  const ExhaustiveResult found = exhaustive_search(cube_and_column(), {0, Face::kEast, 1, Face::kWest}, def);
  EXPECT_FALSE(found.optimum);
  EXPECT_TRUE(found.gave_up);
  EXPECT_EQ(found.expanded, 5u);
  EXPECT_GT(found.proven_below, 0.0);
}

TEST(ExhaustiveSearch, GuidedByTheBoundFindsTheSameOptimumFromFewerStates) {
  const Configuration start = cube_and_column();
  const LocalRequest r{0, Face::kEast, 1, Face::kWest};
  ExhaustiveSearchDef def;
  def.macros = walk_and_turn_macros({radians(30)}, {radians(90)});
  def.cap = 9.0;
  const ExhaustiveResult plain = exhaustive_search(start, r, def);
  def.guided = true;
  const ExhaustiveResult guided = exhaustive_search(start, r, def);
  ASSERT_TRUE(plain.optimum);
  ASSERT_TRUE(guided.optimum);
  EXPECT_NEAR(*guided.optimum, *plain.optimum, 1e-9);
  EXPECT_LT(guided.expanded, plain.expanded / 2);
  std::printf("expanded %zu states guided, %zu not\n", guided.expanded, plain.expanded);
  sim::Simulator sim(start);
  sim::execute(sim, guided.motions);
  EXPECT_TRUE(joined(sim.snapshot(), r));
}

TEST(ExhaustiveSearch, ProvesNoPlanBelowItsCapWhenItRunsOutOfStates) {
  ExhaustiveSearchDef def;
  def.macros = walk_and_turn_macros({radians(30)}, {});
  def.cap = 2.0;  // one cycle: not enough to close 8 r_C
  const ExhaustiveResult found = exhaustive_search(cube_and_column(), {0, Face::kEast, 1, Face::kWest}, def);
  EXPECT_FALSE(found.optimum);
  EXPECT_FALSE(found.gave_up);
  EXPECT_DOUBLE_EQ(found.proven_below, 2.0);
}

}  // namespace
}  // namespace mmc::planner
