#include "sim/table_friction.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace mmc::sim {
namespace {

TEST(TableFriction, ABodyHeldAtOnePointTurnsAboutThatPoint) {
  // A pure torque on a body held hard at (0, 1): in steady state the held point stays still.
  const std::vector<TableContact> contacts = {{{0.0, 1.0}, 1e4}};
  Twist2 v;
  for (int k = 0; k < 200; ++k) v = implicit_velocity_step(v, {1.0, 2.0 / 3.0}, {{0, 0}, 1.0}, contacts, 0.0, 0.0, 0.01);
  const Vec2 at_contact = v.linear + v.angular * perp(Vec2(0.0, 1.0));
  EXPECT_GT(v.angular, 0.0);
  EXPECT_LT(at_contact.norm(), 1e-3 * std::abs(v.angular));
}

TEST(TableFriction, ImplicitStepNeverGrowsTheVelocity) {
  // Friction and spring far too stiff for an explicit step at this h: still no blow-up.
  const std::vector<TableContact> contacts = {{{0.3, -0.2}, 1e6}, {{-1.0, 0.5}, 5e5}};
  Twist2 v{{3.0, -1.0}, 2.0};
  for (int k = 0; k < 100; ++k) {
    const Twist2 next = implicit_velocity_step(v, {1.0, 0.5}, {}, contacts, 1e5, 1e7, 0.1);
    EXPECT_LE(next.linear.norm() + std::abs(next.angular), v.linear.norm() + std::abs(v.angular) + 1e-12);
    v = next;
  }
}

TEST(TableFriction, FreeBodyIntegratesForceAsNewtonSays) {
  const Twist2 v = implicit_velocity_step({{1.0, 0.0}, 0.5}, {2.0, 4.0}, {{2.0, -4.0}, 8.0}, {}, 0.0, 0.0, 0.25);
  EXPECT_NEAR(v.linear.x(), 1.25, 1e-12);
  EXPECT_NEAR(v.linear.y(), -0.5, 1e-12);
  EXPECT_NEAR(v.angular, 1.0, 1e-12);
}

}  // namespace
}  // namespace mmc::sim
