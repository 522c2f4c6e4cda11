// Perturbed starts of the reliability suite: small, rigid per structure, and the same problem.

#include "planner/start_perturbation.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/structures.hpp"
#include "planner/instance_generators.hpp"

namespace mmc::planner {
namespace {

constexpr double kR = kDefaultCubeRadius;

Configuration start_of(int cubes, bool contacts, std::uint64_t seed, double size_rc = 50.0) {
  RandomConfigurationOptions options;
  options.workspace = {size_rc * kR, size_rc * kR};
  options.allow_contacts = contacts;
  return random_configuration(random_target(cubes, cubes / 2, seed), options, seed + 1000);
}

// No two cubes overlap (same heading: they are apart by a full edge along one of their axes).
bool no_overlap(const Configuration& c) {
  for (std::size_t i = 0; i < c.cubes.size(); ++i) {
    for (std::size_t j = i + 1; j < c.cubes.size(); ++j) {
      const Vec2 d = rotate(c.cubes[j].pose.position - c.cubes[i].pose.position, -c.cubes[i].pose.theta).cwiseAbs();
      if (d.maxCoeff() < 2.0 * kR * (1 - 1e-9)) return false;
    }
  }
  return true;
}

TEST(PerturbStart, ZeroLeavesTheStartAsItIs) {
  const Configuration start = start_of(8, false, 3);
  EXPECT_EQ(perturb_start(start, 0.0, kR, 7), start);
}

TEST(PerturbStart, MovesEveryCubeLittleWithoutChangingTheStructures) {
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    // A crowded workspace, so that neighbours and walls limit many draws.
    const Configuration start = start_of(10, false, seed, 16.0);
    const double amplitude = 0.3 * kR;
    const Configuration moved = perturb_start(start, amplitude, kR, seed);
    ASSERT_EQ(moved.cubes.size(), start.cubes.size());
    int cubes_moved = 0;
    for (std::size_t i = 0; i < start.cubes.size(); ++i) {
      const double d = (moved.cubes[i].pose.position - start.cubes[i].pose.position).norm();
      EXPECT_LE(d, amplitude * (1 + 1e-12));
      cubes_moved += d > 0.0;
      EXPECT_EQ(moved.cubes[i].pose.theta, start.cubes[i].pose.theta);
      EXPECT_EQ(moved.cubes[i].type, start.cubes[i].type);
    }
    EXPECT_GT(cubes_moved, 0) << "seed " << seed;
    EXPECT_TRUE(no_overlap(moved)) << "seed " << seed;
    EXPECT_EQ(find_structures(moved).size(), start.cubes.size()) << "seed " << seed;
    EXPECT_EQ(moved.field, start.field);
  }
}

TEST(PerturbStart, StructuresMoveRigidlyAndStayTheSame) {
  int with_contacts = 0;
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    const Configuration start = start_of(10, true, seed, 20.0);
    const std::vector<Structure> before = find_structures(start);
    if (before.size() == start.cubes.size()) continue;
    ++with_contacts;
    const Configuration moved = perturb_start(start, 0.4 * kR, kR, seed);
    EXPECT_EQ(shapes_of(find_structures(moved)), shapes_of(before)) << "seed " << seed;
    EXPECT_TRUE(no_overlap(moved)) << "seed " << seed;
    for (const Structure& s : before) {
      const auto first = static_cast<std::size_t>(s.cubes.front());
      const Vec2 shift = moved.cubes[first].pose.position - start.cubes[first].pose.position;
      for (const int c : s.cubes) {
        const auto k = static_cast<std::size_t>(c);
        EXPECT_NEAR((moved.cubes[k].pose.position - start.cubes[k].pose.position - shift).norm(), 0.0, 1e-15);
      }
    }
  }
  EXPECT_GT(with_contacts, 10);  // the crowded workspace makes sub-assemblies common
}

TEST(PerturbStart, SameSeedSameResult) {
  const Configuration start = start_of(8, false, 11);
  EXPECT_EQ(perturb_start(start, 0.2 * kR, kR, 5), perturb_start(start, 0.2 * kR, kR, 5));
  EXPECT_NE(perturb_start(start, 0.2 * kR, kR, 5), perturb_start(start, 0.2 * kR, kR, 6));
}

// Mid-plan states: a cube resting on the south wall and a domino 0.4 r_C from a single cube
// (about to join). perturb_start would hold both still; perturb_state moves them, the cube
// along its wall only, and never makes cubes overlap.
TEST(PerturbState, MovesStructuresAlongWallsAndUpToEachOther) {
  Configuration c;
  c.workspace = {30 * kR, 30 * kR};
  c.cube_radius = kR;
  c.cubes = {{CubeType::kRed, {{10 * kR, 1.0 * kR}, 0.0}, std::nullopt},      // on the south wall
             {CubeType::kRed, {{20 * kR, 15 * kR}, 0.0}, std::nullopt},      // a domino...
             {CubeType::kBlue, {{20 * kR, 17 * kR}, 0.0}, std::nullopt},
             {CubeType::kBlue, {{20 * kR, 19.4 * kR}, 0.0}, std::nullopt}};  // ...0.4 r_C from a cube
  ASSERT_EQ(find_structures(c).size(), 3u);
  int moved_along = 0;
  int closer = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    EXPECT_EQ(perturb_start(c, 0.2 * kR, kR, seed).cubes[0], c.cubes[0]);  // held still by the wall
    const Configuration moved = perturb_state(c, 0.2 * kR, seed);
    EXPECT_TRUE(no_overlap(moved));
    const Vec2 wall_cube = moved.cubes[0].pose.position - c.cubes[0].pose.position;
    EXPECT_GE(moved.cubes[0].pose.position.y(), kR * (1 - 1e-12));  // never into the wall
    EXPECT_LE(wall_cube.norm(), 0.2 * kR * (1 + 1e-12));
    moved_along += std::abs(wall_cube.x()) > 1e-3 * kR;
    const double gap = (moved.cubes[3].pose.position - moved.cubes[2].pose.position).y() - 2 * kR;
    EXPECT_GE(gap, -1e-9 * kR);
    closer += gap < 0.3 * kR;
  }
  EXPECT_GT(moved_along, 10);
  EXPECT_GT(closer, 3);
  EXPECT_EQ(perturb_state(c, 0.2 * kR, 4), perturb_state(c, 0.2 * kR, 4));
}

}  // namespace
}  // namespace mmc::planner
