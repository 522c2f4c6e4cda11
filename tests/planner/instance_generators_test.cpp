// Random targets and random initial configurations.

#include "planner/instance_generators.hpp"

#include <cmath>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/json_io.hpp"
#include "core/structures.hpp"

namespace mmc::planner {
namespace {

using ::testing::HasSubstr;

TEST(RandomTarget, ValidConnectedAndExactCountsOverThousandsOfSeeds) {
  int targets = 0;
  for (int n = 1; n <= 16; ++n) {
    for (int red = 0; red <= n; ++red) {
      for (std::uint64_t seed = 0; seed < 20; ++seed) {
        const Polyomino t = random_target(n, red, seed * 1000 + static_cast<std::uint64_t>(n));
        ASSERT_EQ(t.size(), static_cast<std::size_t>(n));
        ASSERT_EQ(t.count(CubeType::kRed), static_cast<std::size_t>(red));
        ASSERT_TRUE(t.is_connected()) << t.to_ascii();
        ASSERT_TRUE(t.is_valid()) << t.to_ascii();
        ++targets;
      }
    }
  }
  EXPECT_EQ(targets, 20 * 152);  // 20 seeds × Σ (n + 1) for n = 1..16
}

TEST(RandomTarget, OneColourGrowsAColumn) {
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    EXPECT_EQ(random_target(8, 8, seed).bounding_box().width(), 1);
    EXPECT_EQ(random_target(8, 0, seed).bounding_box().width(), 1);
  }
}

TEST(RandomTarget, SameSeedSameTargetAndSeedsDiffer) {
  EXPECT_EQ(random_target(12, 6, 42), random_target(12, 6, 42));
  std::set<Polyomino> distinct;
  for (std::uint64_t seed = 0; seed < 50; ++seed) distinct.insert(random_target(12, 6, seed));
  EXPECT_GT(distinct.size(), 45u);
}

TEST(RandomTarget, PinnedOutputIsTheSameOnEveryStandardLibrary) {
  // Recorded from this implementation; a change here changes every seeded experiment.
  EXPECT_EQ(random_target(8, 4, 1).to_ascii(), "..B..\n..BRB\nRBR..\n..R..\n");
}

TEST(RandomTarget, ImpossibleRequestsAreUserErrors) {
  EXPECT_THROW(random_target(0, 0, 1), UserError);
  EXPECT_THROW(random_target(-3, 0, 1), UserError);
  EXPECT_THROW(random_target(4, 5, 1), UserError);
  EXPECT_THROW(random_target(4, -1, 1), UserError);
  try {
    random_target(4, 5, 1);
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr("between 0 and the number of cubes (4), not 5"));
  }
}

RandomConfigurationOptions options_50x50() {
  RandomConfigurationOptions o;
  o.workspace = {50 * kDefaultCubeRadius, 50 * kDefaultCubeRadius};
  return o;
}

// Smallest distance from any corner of any cube to the walls.
double wall_distance(const Configuration& c) {
  double d = INFINITY;
  for (const CubeState& cube : c.cubes) {
    for (const Vec2& corner : {Vec2(1, 1), Vec2(1, -1), Vec2(-1, 1), Vec2(-1, -1)}) {
      const Vec2 p = cube.pose.to_world(c.cube_radius * corner);
      d = std::min({d, p.x(), p.y(), c.workspace.width - p.x(), c.workspace.height - p.y()});
    }
  }
  return d;
}

TEST(RandomConfiguration, CubesFitAlignedAndReadBack) {
  int with_sub_assemblies = 0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    const Polyomino target = random_target(12, 6, seed);
    const Configuration c = random_configuration(target, options_50x50(), seed);
    ASSERT_EQ(c.cubes.size(), target.size());
    for (std::size_t i = 0; i < c.cubes.size(); ++i) {
      EXPECT_EQ(c.cubes[i].type, target.cells()[i].type);
      EXPECT_EQ(c.cubes[i].pose.theta, c.field.azimuth);
      EXPECT_FALSE(c.cubes[i].velocity.has_value());
    }
    EXPECT_GE(c.field.azimuth, -kPi);
    EXPECT_LT(c.field.azimuth, kPi);
    EXPECT_EQ(c.field.elevation, Elevation::kNeutral);
    EXPECT_GE(wall_distance(c), kDefaultCubeRadius * (1 - 1e-9));
    // The strict reader accepts it: inside the walls, no overlaps.
    const nlohmann::json j = to_json(c);
    EXPECT_EQ(configuration_from_json(JsonReader(j, "generated")), c);
    const auto structures = find_structures(c);
    for (const Structure& s : structures) EXPECT_TRUE(s.shape.is_valid()) << s.shape.to_ascii();
    if (structures.size() < c.cubes.size()) ++with_sub_assemblies;
  }
  // Cubes that land next to each other connect, as on the table: it happens, but not always.
  EXPECT_GT(with_sub_assemblies, 10);
  EXPECT_LT(with_sub_assemblies, 290);
}

TEST(RandomConfiguration, WithoutContactsEveryCubeStartsAlone) {
  RandomConfigurationOptions o = options_50x50();
  o.allow_contacts = false;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    const Configuration c = random_configuration(random_target(16, 8, seed), o, seed);
    EXPECT_EQ(find_structures(c).size(), 16u);
    for (std::size_t i = 0; i < c.cubes.size(); ++i) {
      for (std::size_t k = i + 1; k < c.cubes.size(); ++k) {
        const double d = (c.cubes[i].pose.position - c.cubes[k].pose.position).norm();
        EXPECT_GT(d, 2.8 * c.cube_radius);  // 2·√2 r_C at the closest (diagonal sites)
      }
    }
  }
}

TEST(RandomConfiguration, SameSeedSameConfigurationBitForBit) {
  const Polyomino target = random_target(10, 5, 9);
  const Configuration a = random_configuration(target, options_50x50(), 123);
  const Configuration b = random_configuration(target, options_50x50(), 123);
  EXPECT_EQ(a, b);
  EXPECT_EQ(to_json(a).dump(), to_json(b).dump());
  EXPECT_NE(random_configuration(target, options_50x50(), 124), a);
}

TEST(RandomConfiguration, ClearanceIsKept) {
  RandomConfigurationOptions o = options_50x50();
  o.wall_clearance = 5 * kDefaultCubeRadius;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    const Configuration c = random_configuration(random_target(8, 4, seed), o, seed);
    EXPECT_GE(wall_distance(c), 5 * kDefaultCubeRadius * (1 - 1e-9));
  }
}

TEST(RandomConfiguration, TooSmallOrBadWorkspacesAreUserErrors) {
  const Polyomino target = random_target(10, 5, 1);
  RandomConfigurationOptions o;
  o.workspace = {6 * kDefaultCubeRadius, 6 * kDefaultCubeRadius};  // room for a few cubes only
  try {
    random_configuration(target, o, 1);
    ADD_FAILURE() << "ten cubes fitted into 6x6 r_C";
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no room for cube"));
  }
  o.workspace = {-1.0, 0.01};
  EXPECT_THROW(random_configuration(target, o, 1), UserError);
  o = options_50x50();
  o.cube_radius = 0.0;
  EXPECT_THROW(random_configuration(target, o, 1), UserError);
  o = options_50x50();
  o.wall_clearance = -1e-3;
  EXPECT_THROW(random_configuration(target, o, 1), UserError);
}

}  // namespace
}  // namespace mmc::planner
