#include "core/structures.hpp"

#include <gtest/gtest.h>

#include "tests/support/shapes.hpp"

namespace mmc {
namespace {

using testing::shape_from_rows;

constexpr double kR = 0.001;  // 1 mm cube radius

Configuration workspace_with(std::vector<CubeState> cubes, double azimuth = 0.0) {
  Configuration c;
  c.workspace = {0.1, 0.1};
  c.cube_radius = kR;
  c.field = {azimuth, Elevation::kNeutral};
  c.cubes = std::move(cubes);
  return c;
}

std::vector<CubeState> place(const Polyomino& shape, const Pose2& frame) {
  return testing::place_shape(shape, frame, kR);
}

TEST(Structures, RecoversAPlacedShapeAtAnyHeading) {
  const Polyomino l = shape_from_rows({"R.", "B.", "RB"});
  for (double theta : {0.0, 0.4, -2.0, 3.0}) {
    const Pose2 frame{{0.05, 0.04}, theta};
    const Configuration config = workspace_with(place(l, frame), theta);
    const auto structures = find_structures(config);
    ASSERT_EQ(structures.size(), 1u) << theta;
    EXPECT_EQ(structures[0].shape, l);
    EXPECT_NEAR((structures[0].frame.position - frame.position).norm(), 0.0, 1e-12);
    EXPECT_NEAR(wrap_angle(structures[0].frame.theta - theta), 0.0, 1e-12);
    for (std::size_t k = 0; k < structures[0].cubes.size(); ++k) {
      const int cube = structures[0].cubes[k];
      EXPECT_EQ(structures[0].cell_of(cube), l.cells()[static_cast<std::size_t>(cube)].pos);
    }
  }
}

TEST(Structures, SameTypeEastWestNeighboursAreNotConnected) {
  const Configuration reds = workspace_with({{CubeType::kRed, {{0.05, 0.05}, 0.0}, std::nullopt},
                                             {CubeType::kRed, {{0.05 + 2 * kR, 0.05}, 0.0}, std::nullopt}});
  EXPECT_TRUE(find_connections(reds).empty());
  EXPECT_EQ(find_structures(reds).size(), 2u);
  Configuration mixed = reds;
  mixed.cubes[1].type = CubeType::kBlue;
  ASSERT_EQ(find_connections(mixed).size(), 1u);
  EXPECT_EQ(find_connections(mixed)[0], (Connection{0, Face::kEast, 1}));
  EXPECT_EQ(find_structures(mixed).size(), 1u);
}

TEST(Structures, GapsAndMisalignmentBreakConnections) {
  const CubeState a{CubeType::kRed, {{0.05, 0.05}, 0.0}, std::nullopt};
  CubeState b{CubeType::kRed, {{0.05, 0.05 + 2 * kR}, 0.0}, std::nullopt};
  EXPECT_EQ(connected_face(a, b, kR, {}), Face::kNorth);
  EXPECT_EQ(connected_face(b, a, kR, {}), Face::kSouth);
  b.pose.position.y() += 0.5 * kR;  // faces half a radius apart
  EXPECT_FALSE(connected_face(a, b, kR, {}));
  b.pose.position.y() -= 0.5 * kR;
  b.pose.theta = 0.5;  // turned away
  EXPECT_FALSE(connected_face(a, b, kR, {}));
}

TEST(Structures, SeveralStructuresAndTheirMultiset) {
  std::vector<CubeState> cubes = place(shape_from_rows({"RB"}), {{0.02, 0.02}, 0.3});
  const auto square = place(shape_from_rows({"RB", "BR"}), {{0.06, 0.06}, 0.3});
  cubes.insert(cubes.end(), square.begin(), square.end());
  cubes.push_back({CubeType::kBlue, {{0.09, 0.02}, 0.3}, std::nullopt});
  const Configuration config = workspace_with(cubes, 0.3);
  const auto structures = find_structures(config);
  ASSERT_EQ(structures.size(), 3u);
  EXPECT_EQ(structures[0].cubes, (std::vector<int>{0, 1}));
  EXPECT_EQ(structures[1].cubes, (std::vector<int>{2, 3, 4, 5}));
  EXPECT_EQ(structure_of(structures, 6), 2);
  const PolyominoMultiset expected({shape_from_rows({"RB"}), shape_from_rows({"RB", "BR"}),
                                    Polyomino::single(CubeType::kBlue)});
  EXPECT_EQ(shapes_of(structures), expected);
  const Vec2 com = structures[1].center_of_mass(kR);
  EXPECT_NEAR((com - Pose2{{0.06, 0.06}, 0.3}.to_world({kR, kR})).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace mmc
