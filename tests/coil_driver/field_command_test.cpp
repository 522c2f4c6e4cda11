// Field commands: the direction convention, elevations and refused commands.

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "coil_driver/field_command.hpp"
#include "core/cube.hpp"
#include "core/geometry.hpp"

namespace mmc::coil {
namespace {

const FieldCommandSettings kSettings{0.005, 0.3};

FieldCommand neutral(double azimuth, double magnitude) {
  return {azimuth, ElevationMode::kNeutral, 0.0, magnitude};
}

TEST(FieldCommand, AzimuthZeroPointsTheFieldNorth) {
  const Vec3 b = field_vector(neutral(0.0, 0.004), kSettings);
  EXPECT_NEAR(b.x(), 0.0, 1e-18);
  EXPECT_DOUBLE_EQ(b.y(), 0.004);
  EXPECT_EQ(b.z(), 0.0);
  // A quarter turn counter-clockwise: north faces point west.
  const Vec3 west = field_vector(neutral(kPi / 2.0, 0.004), kSettings);
  EXPECT_DOUBLE_EQ(west.x(), -0.004);
  EXPECT_NEAR(west.y(), 0.0, 1e-18);
}

TEST(FieldCommand, InPlaneDirectionIsTheNorthFaceDirection) {
  for (double phi = -7.0; phi < 7.0; phi += 0.37) {
    const Vec3 b = field_vector(neutral(phi, 0.002), kSettings);
    const Vec2 n = face_direction(Face::kNorth, phi);
    EXPECT_NEAR(b.x(), 0.002 * n.x(), 1e-18) << phi;
    EXPECT_NEAR(b.y(), 0.002 * n.y(), 1e-18) << phi;
  }
}

TEST(FieldCommand, SouthUpPointsTheFieldDownNorthUpUp) {
  const double phi = 0.7;
  FieldCommand c = neutral(phi, 0.004);
  c.elevation = ElevationMode::kSouthUp;
  const Vec3 south_up = field_vector(c, kSettings);
  c.elevation = ElevationMode::kNorthUp;
  const Vec3 north_up = field_vector(c, kSettings);
  EXPECT_DOUBLE_EQ(south_up.z(), -0.004 * std::sin(0.3));
  EXPECT_DOUBLE_EQ(north_up.z(), 0.004 * std::sin(0.3));
  EXPECT_DOUBLE_EQ(elevation_angle(c, kSettings), 0.3);
  for (const Vec3& b : {south_up, north_up}) {
    EXPECT_NEAR(b.norm(), 0.004, 1e-18);
    const Vec2 horizontal(b.x(), b.y());
    EXPECT_NEAR(horizontal.norm(), 0.004 * std::cos(0.3), 1e-18);
    EXPECT_NEAR(heading_of(horizontal), heading_of(face_direction(Face::kNorth, phi)), 1e-12);
  }
}

TEST(FieldCommand, ExplicitElevation) {
  const FieldCommand c{0.0, ElevationMode::kExplicit, -kPi / 2.0, 0.003};
  const Vec3 b = field_vector(c, kSettings);
  EXPECT_NEAR(b.x(), 0.0, 1e-18);
  EXPECT_NEAR(b.y(), 0.0, 1e-18);
  EXPECT_DOUBLE_EQ(b.z(), -0.003);
}

TEST(FieldCommand, NonFiniteAndOutOfRangeCommandsAreRefused) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const FieldCommand bad[] = {
      neutral(nan, 0.001),
      neutral(inf, 0.001),
      neutral(0.0, nan),
      neutral(0.0, inf),
      neutral(0.0, -1e-9),
      neutral(0.0, 0.005000001),
      neutral(0.0, 1e300),
      {0.0, ElevationMode::kExplicit, nan, 0.001},
      {0.0, ElevationMode::kExplicit, 1.6, 0.001},
      {0.0, static_cast<ElevationMode>(17), 0.0, 0.001},
  };
  for (const FieldCommand& c : bad) {
    EXPECT_TRUE(field_command_problem(c, kSettings)) << c.azimuth << " " << c.magnitude;
  }
  EXPECT_FALSE(field_command_problem(neutral(1e6, 0.005), kSettings));
  EXPECT_FALSE(field_command_problem(neutral(0.0, 0.0), kSettings));
  // The explicit angle is ignored unless the mode is explicit.
  EXPECT_FALSE(field_command_problem({0.0, ElevationMode::kSouthUp, nan, 0.001}, kSettings));
}

TEST(FieldCommand, FieldCommandOfInvertsFieldVector) {
  for (double phi = -3.1; phi < 3.14; phi += 0.41) {
    for (const ElevationMode mode : {ElevationMode::kNeutral, ElevationMode::kSouthUp, ElevationMode::kNorthUp}) {
      const FieldCommand c{phi, mode, 0.0, 0.0031};
      const FieldCommand back = field_command_of(field_vector(c, kSettings));
      EXPECT_NEAR(back.azimuth, phi, 1e-12);
      EXPECT_NEAR(back.elevation_angle, elevation_angle(c, kSettings), 1e-12);
      EXPECT_NEAR(back.magnitude, 0.0031, 1e-15);
      EXPECT_EQ(nearest_pivot_mode(back.elevation_angle, kSettings), mode) << phi;
    }
  }
  // Straight down: no azimuth, south-up; nothing at all: neutral.
  const FieldCommand down = field_command_of(Vec3(0.0, 0.0, -0.002));
  EXPECT_EQ(down.azimuth, 0.0);
  EXPECT_DOUBLE_EQ(down.elevation_angle, -kPi / 2.0);
  EXPECT_EQ(nearest_pivot_mode(down.elevation_angle, kSettings), ElevationMode::kSouthUp);
  EXPECT_EQ(nearest_pivot_mode(field_command_of(Vec3::Zero()).elevation_angle, kSettings), ElevationMode::kNeutral);
  // Half the pivot elevation is the boundary.
  EXPECT_EQ(nearest_pivot_mode(0.149, kSettings), ElevationMode::kNeutral);
  EXPECT_EQ(nearest_pivot_mode(0.151, kSettings), ElevationMode::kNorthUp);
  EXPECT_EQ(nearest_pivot_mode(-0.151, kSettings), ElevationMode::kSouthUp);
}

}  // namespace
}  // namespace mmc::coil
