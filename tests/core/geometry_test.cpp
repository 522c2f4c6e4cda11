#include "core/geometry.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace mmc {
namespace {

TEST(WrapAngle, MapsIntoHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);  // −π is outside (−π, π]
  EXPECT_NEAR(wrap_angle(3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(2.5 * kPi), 0.5 * kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-2.5 * kPi), -0.5 * kPi, 1e-12);
  for (double a = -20.0; a < 20.0; a += 0.37) {
    const double w = wrap_angle(a);
    EXPECT_GT(w, -kPi);
    EXPECT_LE(w, kPi);
    EXPECT_NEAR(std::remainder(a - w, 2.0 * kPi), 0.0, 1e-9);
  }
}

TEST(Rotate, QuarterTurnsAndPerp) {
  const Vec2 v = rotate({1.0, 0.0}, kPi / 2);
  EXPECT_NEAR(v.x(), 0.0, 1e-15);
  EXPECT_NEAR(v.y(), 1.0, 1e-15);
  EXPECT_EQ(perp({2.0, 3.0}), Vec2(-3.0, 2.0));
  EXPECT_NEAR(heading_of({0.0, -1.0}), -kPi / 2, 1e-15);
}

TEST(Pose2, ToWorldAndBackAndCompose) {
  const Pose2 a{{1.0, 2.0}, 0.7};
  const Pose2 b{{-0.5, 0.25}, -1.9};
  const Vec2 p{0.3, -0.8};
  const Vec2 back = a.to_local(a.to_world(p));
  EXPECT_NEAR((back - p).norm(), 0.0, 1e-14);
  const Pose2 ab = a.compose(b);
  EXPECT_NEAR((ab.to_world(p) - a.to_world(b.to_world(p))).norm(), 0.0, 1e-14);
  const Pose2 identity = a.compose(a.inverse());
  EXPECT_NEAR(identity.position.norm(), 0.0, 1e-14);
  EXPECT_NEAR(identity.theta, 0.0, 1e-15);
}

}  // namespace
}  // namespace mmc
