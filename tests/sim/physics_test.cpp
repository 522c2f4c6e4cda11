// Behaviour checks of the simulator a physicist would make (docs/architecture.md, "Physics model").

#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/json_reader.hpp"
#include "sim/motion_executor.hpp"
#include "sim/sim_params.hpp"
#include "sim/simulator.hpp"
#include "tests/support/shapes.hpp"

namespace mmc::sim {
namespace {

using testing::empty_workspace;
using testing::place_shape;
using testing::shape_from_rows;

constexpr double kR = 0.0005;  // 0.5 mm cube radius
constexpr double kDeg = radians(1.0);

// The 19 fixed tetrominoes, in a checkerboard colouring (always valid).
std::vector<Polyomino> fixed_tetrominoes() {
  std::set<Polyomino> shapes;
  for (int mask = 0; mask < (1 << 16); ++mask) {
    if (__builtin_popcount(static_cast<unsigned>(mask)) != 4) continue;
    std::vector<Cell> cells;
    for (int k = 0; k < 16; ++k) {
      if (mask & (1 << k)) cells.push_back({{k % 4, k / 4}, (k % 4 + k / 4) % 2 ? CubeType::kBlue : CubeType::kRed});
    }
    const Polyomino p(cells);
    // Recolour from the canonical cells so equal shapes get equal colourings.
    std::vector<Cell> recoloured;
    for (const Cell& c : p.cells()) recoloured.push_back({c.pos, (c.pos.x + c.pos.y) % 2 ? CubeType::kBlue : CubeType::kRed});
    const Polyomino q(recoloured);
    if (q.is_connected()) shapes.insert(q);
  }
  return {shapes.begin(), shapes.end()};
}

Vec2 center_of_mass(const Simulator& sim) {
  Vec2 sum = Vec2::Zero();
  for (std::size_t i = 0; i < sim.cube_count(); ++i) sum += sim.cube(i).pose.position;
  return sum / static_cast<double>(sim.cube_count());
}

Simulator simulator_with(const Polyomino& shape, double azimuth, Vec2 where_rc = {50, 50}) {
  Configuration c = empty_workspace(100, 100, kR, azimuth);
  c.cubes = place_shape(shape, {where_rc * kR, azimuth}, kR);
  return Simulator(c);
}

TEST(Tetrominoes, ThereAreNineteenFixedOnes) { EXPECT_EQ(fixed_tetrominoes().size(), 19u); }

// Displacement per cycle within 10 % of 2·sin(α/2)·|a| and perpendicular to a within 5°.
TEST(PivotWalk, DisplacementMatchesTheFormulaForACubeAndEveryTetromino) {
  std::vector<Polyomino> shapes = fixed_tetrominoes();
  shapes.insert(shapes.begin(), Polyomino::single(CubeType::kRed));
  const double azimuth = 0.3;
  for (const Polyomino& shape : shapes) {
    for (const double alpha : {40 * kDeg, 20 * kDeg}) {
      Simulator sim = simulator_with(shape, azimuth);
      sim.advance(0.2);
      ASSERT_EQ(sim.structures().size(), 1u) << shape.to_ascii();
      const Vec2 start = center_of_mass(sim);
      const int cycles = 3;
      execute(sim, {PivotWalk{alpha, cycles}});
      const Vec2 step = (center_of_mass(sim) - start) / cycles;
      const Vec2 axis = rotate(shape.pivot_axis(kR), azimuth);
      const double expected = 2.0 * std::sin(alpha / 2) * axis.norm();
      EXPECT_NEAR(step.norm() / expected, 1.0, 0.10) << shape.to_ascii() << "alpha " << alpha / kDeg;
      const double angle = std::acos(std::abs(step.normalized().dot(axis.normalized())));
      EXPECT_NEAR(angle, kPi / 2, 5 * kDeg) << shape.to_ascii();
      // Positive α walks to the left of the axis.
      EXPECT_GT(perp(axis).dot(step), 0.0) << shape.to_ascii();
      EXPECT_EQ(sim.structures().size(), 1u) << "the walk broke the structure\n" << shape.to_ascii();
    }
  }
}

TEST(PivotWalk, LeftThenRightReturnsNearTheStart) {
  for (const Polyomino& shape : {Polyomino::single(CubeType::kBlue), shape_from_rows({"R.", "B.", "RB"})}) {
    Simulator sim = simulator_with(shape, -0.7);
    sim.advance(0.2);
    const Vec2 start = center_of_mass(sim);
    execute(sim, {PivotWalk{30 * kDeg, 4}});
    const double walked = (center_of_mass(sim) - start).norm();
    execute(sim, {PivotWalk{-30 * kDeg, 4}});
    EXPECT_GT(walked, 3.0 * kR);
    EXPECT_LT((center_of_mass(sim) - start).norm(), 0.05 * walked) << shape.to_ascii();
  }
}

TEST(Rotation, StructureTurnsAboutItsCentreOfMassAndEndsAligned) {
  const Polyomino l = shape_from_rows({"R.", "B.", "RB"});
  Simulator sim = simulator_with(l, 0.0);
  sim.advance(0.2);
  const Vec2 start = center_of_mass(sim);
  const Execution run = execute(sim, {Rotate{2 * kPi}});
  EXPECT_LT((center_of_mass(sim) - start).norm(), 0.1 * kR);
  for (std::size_t i = 0; i < sim.cube_count(); ++i) {
    EXPECT_LT(std::abs(wrap_angle(sim.cube(i).pose.theta - sim.field().azimuth)), 1 * kDeg);
  }
  EXPECT_NEAR(sim.field().azimuth, 2 * kPi, 1e-9);
  // The executor records the settling as an explicit wait for the hardware to replay.
  ASSERT_GE(run.executed.size(), 1u);
  EXPECT_EQ(run.executed.front(), Motion(Rotate{2 * kPi}));
  EXPECT_EQ(sim.structures().size(), 1u);
}

TEST(Rotation, PartialTurnEndsWithEveryStructureAligned) {
  Configuration c = empty_workspace(60, 60, kR, 0.0);
  c.cubes = place_shape(shape_from_rows({"RBRB"}), {{15 * kR, 15 * kR}, 0.0}, kR);
  const auto more = place_shape(Polyomino::single(CubeType::kRed), {{40 * kR, 40 * kR}, 0.0}, kR);
  c.cubes.insert(c.cubes.end(), more.begin(), more.end());
  Simulator sim(c);
  execute(sim, {Rotate{1.2}});
  EXPECT_TRUE(sim.is_aligned());
  for (std::size_t i = 0; i < sim.cube_count(); ++i) {
    EXPECT_LT(std::abs(wrap_angle(sim.cube(i).pose.theta - 1.2)), 1 * kDeg);
  }
}

Simulator two_cubes(CubeType a, CubeType b, Vec2 offset_rc) {
  Configuration c = empty_workspace(40, 40, kR, 0.0);
  c.cubes = {{a, {{20 * kR, 20 * kR}, 0.0}, std::nullopt},
             {b, {{(20 + offset_rc.x()) * kR, (20 + offset_rc.y()) * kR}, 0.0}, std::nullopt}};
  return Simulator(c);
}

TEST(Magnets, NorthSouthNeighboursThreeRadiiApartAttractAndConnect) {
  Simulator sim = two_cubes(CubeType::kRed, CubeType::kRed, {0, 3});
  EXPECT_TRUE(sim.connections().empty());
  sim.advance(3.0);
  ASSERT_EQ(sim.connections().size(), 1u);
  EXPECT_EQ(sim.connections()[0], (Connection{0, Face::kNorth, 1}));
  const auto events = sim.take_connection_events();
  ASSERT_FALSE(events.empty());
  EXPECT_TRUE(events.back().made);
  EXPECT_GT(events.back().time, 0.0);
}

// Per-cube scatter (SimParams::per_cube): weaker magnets pull later; more friction slows the
// pull too; a list of the wrong length is refused.
TEST(Magnets, ScatteredCubesPullWithTheirOwnStrength) {
  const auto connect_time = [](const std::vector<CubeVariation>& per_cube) {
    Configuration c = empty_workspace(40, 40, kR, 0.0);
    c.cubes = {{CubeType::kRed, {{20 * kR, 20 * kR}, 0.0}, std::nullopt},
               {CubeType::kRed, {{20 * kR, 23.2 * kR}, 0.0}, std::nullopt}};
    SimParams p;
    p.per_cube = per_cube;
    Simulator sim(c, p);
    while (sim.connections().empty() && sim.time() < 30.0) sim.step();
    return sim.time();
  };
  const double nominal = connect_time({});
  EXPECT_EQ(connect_time({{1.0, 1.0}, {1.0, 1.0}}), nominal);  // all nominal: the very same run
  EXPECT_GT(connect_time({{0.7, 1.0}, {0.7, 1.0}}), 1.2 * nominal);
  EXPECT_GT(connect_time({{1.0, 2.0}, {1.0, 2.0}}), 1.2 * nominal);
  EXPECT_LT(connect_time({{1.3, 1.0}, {1.3, 1.0}}), nominal);
  Configuration one = empty_workspace(40, 40, kR, 0.0);
  one.cubes = {{CubeType::kRed, {{20 * kR, 20 * kR}, 0.0}, std::nullopt}};
  SimParams two;
  two.per_cube = {{1.0, 1.0}, {1.0, 1.0}};
  EXPECT_THROW(Simulator(one, two), UserError);
}

TEST(Magnets, RedAndBlueSideBySideConnect) {
  Simulator sim = two_cubes(CubeType::kRed, CubeType::kBlue, {3, 0});
  sim.advance(3.0);
  ASSERT_EQ(sim.connections().size(), 1u);
  EXPECT_EQ(sim.connections()[0].face_a, Face::kEast);
}

TEST(Magnets, TwoRedCubesSideBySideRepelAndStayApart) {
  Simulator sim = two_cubes(CubeType::kRed, CubeType::kRed, {3, 0});
  sim.advance(3.0);
  EXPECT_TRUE(sim.connections().empty());
  const double gap = (sim.cube(1).pose.position - sim.cube(0).pose.position).norm();
  EXPECT_GT(gap, 3.0 * kR);  // pushed farther apart than they started
}

TEST(Walls, ACubeWalkingIntoAWallAt30DegreesSlidesAlongIt) {
  // A single cube walks along R(φ)·(−1, 0) for α > 0; φ = −150° walks at 30° from +x, the
  // east wall's normal.
  const double azimuth = -150 * kDeg;
  Configuration c = empty_workspace(30, 60, kR, azimuth);
  c.cubes = {{CubeType::kRed, {{26 * kR, 10 * kR}, azimuth}, std::nullopt}};
  Simulator sim(c);
  const double step = 2.0 * std::sin(20 * kDeg) * 2.0 * kR;  // |d| for α = 40°
  execute(sim, {PivotWalk{40 * kDeg, 6}});
  const Vec2 at_wall = sim.cube(0).pose.position;
  EXPECT_GT(at_wall.x(), 28.0 * kR);  // reached the wall (x = 30 r_C at the inner face)
  execute(sim, {PivotWalk{40 * kDeg, 6}});
  const Vec2 later = sim.cube(0).pose.position;
  EXPECT_LT(later.x(), 30.0 * kR);
  // Free, the cube would move step·sin 30° along the wall per cycle; against it, at least half.
  EXPECT_GT((later.y() - at_wall.y()) / 6.0, 0.5 * step * 0.5);
}

TEST(Bonds, OverloadedBondsBreakAndPartingIsObservable) {
  Configuration c = empty_workspace(40, 40, kR, 0.0);
  c.cubes = place_shape(shape_from_rows({"R", "B"}), {{20 * kR, 20 * kR}, 0.0}, kR);
  c.cubes[0].velocity = Twist2{{0.0, -40 * kR}, 0.0};  // flung apart at 40 r_C/s each
  c.cubes[1].velocity = Twist2{{0.0, 40 * kR}, 0.0};
  Simulator sim(c);
  ASSERT_EQ(sim.connections().size(), 1u);
  sim.advance(0.1);
  EXPECT_GE(sim.bonds_broken(), 1);
  EXPECT_TRUE(sim.connections().empty());
  const auto events = sim.take_connection_events();
  ASSERT_FALSE(events.empty());
  EXPECT_FALSE(events.front().made);
}

// Whatever a parameter file may say, the simulation stays finite and on the table: each set
// pushes the parameters that drive the dynamics to an end of their ranges, on a crowded table.
// (Without any friction, magnets at 500 times their strength fling cubes at walls and at each
// other faster than a cube's width a step.)
TEST(Limits, ParametersAtTheEndsOfTheirRangesKeepTheCubesOnTheTableAndApart) {
  const std::vector<nlohmann::json> extremes = {
      {{"magnet", {{"strength", 1000.0}, {"min_separation", 0.01}}}},
      {{"magnet", {{"strength", 1000.0}, {"min_separation", 0.01}}},
       {"alignment", {{"stiffness", 1e6}}},
       {"friction", {{"rate", 1000.0}, {"angular_rate", 1000.0}, {"cube_cube", 10.0}, {"cube_wall", 10.0}}}},
      {{"magnet", {{"strength", 1000.0}}},
       {"alignment", {{"stiffness", 1e6}}},
       {"friction", {{"rate", 0.0}, {"angular_rate", 0.0}, {"nominal_fraction", 0.0}, {"cube_cube", 0.0}}}},
  };
  for (const nlohmann::json& j : extremes) {
    Configuration c = empty_workspace(12, 12, kR, 0.0);
    for (int k = 0; k < 9; ++k) {  // a 3 × 3 block of cubes 2.5 r_C apart, colours alternating
      const Vec2 at = Vec2{3.5 + 2.5 * (k % 3), 3.5 + 2.5 * (k / 3)} * kR;
      c.cubes.push_back({k % 2 ? CubeType::kBlue : CubeType::kRed, {at, 0.1 * k}, {}});
    }
    Simulator sim(c, sim_params_from_json(JsonReader(j, "limits.json")));
    execute(sim, {Rotate{1.0}, PivotWalk{40 * kDeg, 4}, Rotate{-2.5}, PivotWalk{-60 * kDeg, 3}, Wait{2.0}});
    // A cube's centre is at least its half width, r_C, from a wall's inner face and 2 r_C from
    // another cube's; Box2D's contacts may yield by a few hundredths.
    const double half_width = 0.95 * kR;
    for (std::size_t i = 0; i < sim.cube_count(); ++i) {
      const Pose2 pose = sim.cube(i).pose;
      ASSERT_TRUE(std::isfinite(pose.position.x()) && std::isfinite(pose.position.y()) && std::isfinite(pose.theta))
          << j.dump() << " cube " << i;
      EXPECT_GT(pose.position.x(), half_width) << j.dump() << " cube " << i;
      EXPECT_LT(pose.position.x(), c.workspace.width - half_width) << j.dump() << " cube " << i;
      EXPECT_GT(pose.position.y(), half_width) << j.dump() << " cube " << i;
      EXPECT_LT(pose.position.y(), c.workspace.height - half_width) << j.dump() << " cube " << i;
      for (std::size_t k = i + 1; k < sim.cube_count(); ++k) {
        EXPECT_GT((sim.cube(k).pose.position - pose.position).norm(), 2.0 * half_width) << j.dump() << " cubes " << i << ", " << k;
      }
    }
  }
}

}  // namespace
}  // namespace mmc::sim
