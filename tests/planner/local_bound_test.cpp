// The local lower bound against what the simulator does: one walking cycle against the length
// the argument allows, and the bound against the cheapest plan an exhaustive search finds.

#include "planner/local_bound.hpp"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "core/structures.hpp"
#include "planner/exhaustive_search.hpp"
#include "planner/local_planner.hpp"
#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"
#include "tests/support/shapes.hpp"

namespace mmc::planner {
namespace {

using testing::shape_from_rows;

constexpr double kR = 0.0005;

Configuration scene(const std::vector<std::pair<Polyomino, Vec2>>& parts, double width, double height) {
  return testing::scene_of(parts, width, height, kR);
}

TEST(LocalBound, OneSimulatedCycleWalksNoFartherThanTheMarginAllows) {
  for (const auto& rows : std::vector<std::vector<std::string>>{{"R"}, {"R", "B"}, {"R.", "BR"}, {"RBR", ".B."}}) {
    const Polyomino shape = shape_from_rows(rows);
    for (const double degrees : {5.0, 20.0, 40.0, 60.0}) {
      sim::Simulator sim(scene({{shape, {25, 25}}}, 50, 50));
      const Vec2 before = find_structures(sim.snapshot())[0].center_of_mass(kR);
      sim::execute(sim, {PivotWalk{radians(degrees), 1}, Wait{0.5}});
      const Vec2 after = find_structures(sim.snapshot())[0].center_of_mass(kR);
      const double formula = shape.walk_displacement(radians(degrees), kR).norm();
      EXPECT_LE((after - before).norm(), kWalkMargin * formula) << shape.to_ascii() << degrees << " deg";
    }
  }
}

TEST(LocalBound, IsZeroWithinTheMagnetsReachAndForRefusedRequests) {
  const Polyomino red = Polyomino::single(CubeType::kRed);
  const Polyomino blue = Polyomino::single(CubeType::kBlue);
  const Configuration near = scene({{red, {20, 25}}, {blue, {24, 25}}}, 50, 50);
  EXPECT_EQ(local_lower_bound(near, {0, Face::kEast, 1, Face::kWest}, radians(40)).cost, 0.0);
  EXPECT_EQ(local_lower_bound(near, {0, Face::kEast, 7, Face::kWest}, radians(40)).cost, 0.0);
  const Configuration far = scene({{red, {10, 25}}, {blue, {40, 25}}}, 50, 50);
  const LocalBound bound = local_lower_bound(far, {0, Face::kEast, 1, Face::kWest}, radians(40));
  EXPECT_TRUE(bound.needs_wall);  // two single cubes walk alike
  EXPECT_NEAR(bound.distance, 30.0 - 5.0, 1e-9);
  EXPECT_GT(bound.cost, bound.distance / 2.0);  // the walk to a wall comes first
}

struct SmallProblem {
  const char* name;
  Configuration start;
  LocalRequest request;
};

std::vector<SmallProblem> small_problems() {
  const Polyomino red = Polyomino::single(CubeType::kRed);
  const Polyomino blue = Polyomino::single(CubeType::kBlue);
  const Polyomino column = shape_from_rows({"B", "B"});  // longer pivot axis: walks faster than a cube
  std::vector<SmallProblem> problems;
  // A cube west of a column: the pair's distance changes at every cycle, no wall needed.
  problems.push_back({"cube and column", scene({{red, {12, 15}}, {column, {20, 15}}}, 40, 30), {0, Face::kEast, 1, Face::kWest}});
  // Two cubes walk alike: only the wall 3 r_C west of the red one lets the blue one catch up.
  problems.push_back({"two cubes by a wall", scene({{red, {3, 15}}, {blue, {11, 15}}}, 40, 30), {0, Face::kEast, 1, Face::kWest}});
  return problems;
}

// Checks the bound of one measure on every small problem against uniform-cost search over walks
// of one cycle at ±each α and quarter turns, and prints how tight it is.
void expect_below_exhaustive_optimum(LocalObjective measure, double alpha_max, const std::vector<double>& alphas_deg,
                                     double cap) {
  ExhaustiveSearchDef def;
  std::vector<double> alphas;
  for (const double a : alphas_deg) alphas.push_back(radians(a));
  def.macros = walk_and_turn_macros(alphas, {radians(90)});
  def.measure = measure;
  def.cap = cap;
  for (const SmallProblem& p : small_problems()) {
    const LocalBound bound = local_lower_bound(p.start, p.request, alpha_max);
    const double value = measure == LocalObjective::kCost ? bound.cost : bound.steps;
    const ExhaustiveResult optimum = exhaustive_search(p.start, p.request, def);
    ASSERT_TRUE(optimum.optimum) << p.name;
    EXPECT_GT(value, 0.0) << p.name;
    EXPECT_LE(value, *optimum.optimum) << p.name;
    std::printf("%s: %s bound %.2f, exhaustive optimum %.2f (ratio %.2f)\n", p.name,
                measure == LocalObjective::kCost ? "cost (rad)" : "steps", value, *optimum.optimum,
                *optimum.optimum / value);
  }
}

TEST(LocalBound, IsNeverAboveTheExhaustiveOptimumOfCost) {
  expect_below_exhaustive_optimum(LocalObjective::kCost, radians(40), {10, 30}, 9.0);
}

TEST(LocalBound, IsNeverAboveTheExhaustiveOptimumOfSteps) {
  expect_below_exhaustive_optimum(LocalObjective::kSteps, radians(60), {30, 60}, 12.0);
}

}  // namespace
}  // namespace mmc::planner
