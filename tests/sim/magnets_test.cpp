#include "sim/magnets.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace mmc::sim {
namespace {

TEST(DipoleForce, CoaxialMagnetsHeadToTailAttractWithTwoMuOverRToTheFourth) {
  const Magnet a{{0, 0}, {1, 0}};
  const Magnet b{{2, 0}, {1, 0}};
  const Vec2 f = dipole_force(a, b, 3.0, 0.1);
  EXPECT_NEAR(f.x(), -2.0 * 3.0 / 16.0, 1e-12);  // on b, toward a
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
  // Newton's third law.
  const Vec2 back = dipole_force(b, a, 3.0, 0.1);
  EXPECT_NEAR((f + back).norm(), 0.0, 1e-12);
}

TEST(DipoleForce, SideBySideParallelMagnetsRepel) {
  const Magnet a{{0, 0}, {0, 1}};
  const Magnet b{{1, 0}, {0, 1}};
  const Vec2 f = dipole_force(a, b, 1.0, 0.1);
  EXPECT_GT(f.x(), 0.0);  // b pushed away along +x
  EXPECT_NEAR(f.x(), 1.0, 1e-12);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
}

TEST(DipoleForce, SeparationIsClampedFromBelow) {
  const Magnet a{{0, 0}, {1, 0}};
  const Magnet near{{1e-6, 0}, {1, 0}};
  const Magnet at_clamp{{0.5, 0}, {1, 0}};
  EXPECT_NEAR(dipole_force(a, near, 1.0, 0.5).norm(), dipole_force(a, at_clamp, 1.0, 0.5).norm(), 1e-9);
  EXPECT_TRUE(std::isfinite(dipole_force(a, Magnet{{0, 0}, {1, 0}}, 1.0, 0.5).norm()));
}

TEST(CubeMagnets, PolesFollowTheCubeType) {
  const auto red = cube_magnets(CubeType::kRed, {{0, 0}, 0.0}, 0.75);
  const auto blue = cube_magnets(CubeType::kBlue, {{0, 0}, 0.0}, 0.75);
  // N face: north pole out (+y); S face: south pole out, so the moment points in (+y).
  EXPECT_NEAR((red[0].moment - Vec2(0, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((red[2].moment - Vec2(0, 1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((red[0].position - Vec2(0, 0.75)).norm(), 0.0, 1e-15);
  // East and west: out on red, in on blue.
  EXPECT_NEAR((red[1].moment - Vec2(1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((red[3].moment - Vec2(-1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((blue[1].moment - Vec2(-1, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((blue[3].moment - Vec2(1, 0)).norm(), 0.0, 1e-15);
}

Wrench between(CubeType ta, Vec2 pa, CubeType tb, Vec2 pb, int nearest, Wrench* on_a = nullptr) {
  const MagnetParams params{1.0, 0.75, 5.0, nearest, 0.3};
  Wrench wa, wb;
  add_magnet_forces(cube_magnets(ta, {pa, 0.0}, 0.75), pa, cube_magnets(tb, {pb, 0.0}, 0.75), pb, params, wa, wb);
  if (on_a) *on_a = wa;
  return wb;
}

TEST(MagnetForces, CubePairsAttractOrRepelAsTheirFacesSay) {
  // North–south: attract, whatever the types.
  EXPECT_LT(between(CubeType::kRed, {0, 0}, CubeType::kRed, {0, 2.5}, 4).force.y(), 0.0);
  EXPECT_LT(between(CubeType::kBlue, {0, 0}, CubeType::kRed, {0, 2.5}, 4).force.y(), 0.0);
  // East–west: red–blue attract, red–red and blue–blue repel.
  EXPECT_LT(between(CubeType::kRed, {0, 0}, CubeType::kBlue, {2.5, 0}, 4).force.x(), 0.0);
  EXPECT_GT(between(CubeType::kRed, {0, 0}, CubeType::kRed, {2.5, 0}, 4).force.x(), 0.0);
  EXPECT_GT(between(CubeType::kBlue, {0, 0}, CubeType::kBlue, {2.5, 0}, 4).force.x(), 0.0);
}

TEST(MagnetForces, ForcesAreEqualAndOppositeForEveryNearestCount) {
  for (int k : {1, 4, 16}) {
    Wrench on_a;
    const Wrench on_b = between(CubeType::kRed, {0, 0}, CubeType::kBlue, {2.3, 0.7}, k, &on_a);
    EXPECT_NEAR((on_a.force + on_b.force).norm(), 0.0, 1e-12) << k;
  }
  // More magnet pairs, a different (not larger by construction) total: k matters.
  EXPECT_NE(between(CubeType::kRed, {0, 0}, CubeType::kBlue, {2.3, 0.7}, 1).force.x(),
            between(CubeType::kRed, {0, 0}, CubeType::kBlue, {2.3, 0.7}, 16).force.x());
}

}  // namespace
}  // namespace mmc::sim
