#include "core/cube.hpp"

#include <gtest/gtest.h>

namespace mmc {
namespace {

TEST(Cube, FaceDirectionsFollowTheFieldAzimuth) {
  // With azimuth 0 the north face points to world +y and the east face to +x.
  EXPECT_NEAR((face_direction(Face::kNorth, 0.0) - Vec2(0, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((face_direction(Face::kEast, 0.0) - Vec2(1, 0)).norm(), 0.0, 1e-15);
  // A quarter turn counter-clockwise sends north to west.
  EXPECT_NEAR((face_direction(Face::kNorth, kPi / 2) - Vec2(-1, 0)).norm(), 0.0, 1e-15);
  for (Face f : kAllFaces) {
    EXPECT_NEAR((face_normal(f) + face_normal(opposite(f))).norm(), 0.0, 0.0);
    EXPECT_EQ(opposite(opposite(f)), f);
  }
}

TEST(Cube, NorthSouthAlwaysAttractEastWestOnlyAcrossTypes) {
  for (CubeType a : {CubeType::kRed, CubeType::kBlue}) {
    for (CubeType b : {CubeType::kRed, CubeType::kBlue}) {
      EXPECT_TRUE(faces_attract(a, Face::kNorth, b));
      EXPECT_TRUE(faces_attract(a, Face::kSouth, b));
      EXPECT_EQ(faces_attract(a, Face::kEast, b), a != b);
      EXPECT_EQ(faces_attract(a, Face::kWest, b), a != b);
    }
  }
}

TEST(Cube, ParsesNamesAndRejectsOthers) {
  EXPECT_EQ(parse_cube_type("red"), CubeType::kRed);
  EXPECT_EQ(parse_cube_type("blue"), CubeType::kBlue);
  EXPECT_FALSE(parse_cube_type("green"));
  EXPECT_FALSE(parse_cube_type("Red"));
  EXPECT_EQ(parse_face("n"), Face::kNorth);
  EXPECT_EQ(parse_face("West"), Face::kWest);
  EXPECT_FALSE(parse_face("up"));
  for (Face f : kAllFaces) EXPECT_EQ(parse_face(to_string(f)), f);
}

}  // namespace
}  // namespace mmc
