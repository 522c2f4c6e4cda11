// Saturation that keeps the field direction, and the rate limit.

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "coil_driver/current_limits.hpp"
#include "tests/coil_driver/coil_fixtures.hpp"

namespace mmc::coil {
namespace {

using testing::angle_between;

EndpointLimits limits(double max_power) {
  return {Vec3(5.0, 5.0, 4.0), Vec3(1.5, 1.5, 1.2), max_power};
}

CurrentLine line_for(const FieldModel& model, const Vec3& field) {
  return {model.currents(Vec3::Zero()), model.currents_for_change(field)};
}

TEST(CurrentLimits, RequestInsideTheLimitsIsUntouched) {
  const FieldModel model = testing::coupled_model();
  const Vec3 b(0.001, -0.002, 0.0005);
  const Saturation s = saturate(line_for(model, b), limits(1000.0));
  EXPECT_EQ(s.scale, 1.0);
  EXPECT_FALSE(s.saturated());
  EXPECT_EQ(s.bound, SaturationBound::kNone);
  EXPECT_LT((s.current - model.currents(b)).norm(), 1e-15);
}

TEST(CurrentLimits, SaturationByCurrentKeepsTheFieldDirection) {
  const FieldModel model = testing::coupled_model();
  const Vec3 b(0.012, 0.003, -0.002);  // x would need ~13 A
  const EndpointLimits l = limits(1000.0);
  const Saturation s = saturate(line_for(model, b), l);
  EXPECT_TRUE(s.saturated());
  EXPECT_TRUE(s.direction_kept);
  EXPECT_EQ(s.bound, SaturationBound::kCurrent);
  EXPECT_TRUE(within_limits(s.current, l));
  EXPECT_NEAR(std::abs(s.current.x()), 5.0, 5.0 * 2e-9);  // the x channel sits on its limit
  // The whole field, offset included, points where the request did (to rounding).
  EXPECT_LT(angle_between(model.field(s.current), b), 1e-12);
  EXPECT_NEAR(model.field(s.current).norm(), s.scale * b.norm(), 1e-15);
}

TEST(CurrentLimits, SaturationByPowerKeepsTheFieldDirection) {
  const FieldModel model = testing::coupled_model();
  const Vec3 b(0.003, 0.003, 0.003);  // ~3.3, 3.4, 2.8 A: 43 W, inside every channel limit
  const EndpointLimits l = limits(20.0);
  const Saturation s = saturate(line_for(model, b), l);
  EXPECT_EQ(s.bound, SaturationBound::kPower);
  EXPECT_TRUE(within_limits(s.current, l));
  EXPECT_NEAR(coil_power(s.current, l.resistance), 20.0, 20.0 * 2e-9);
  EXPECT_LT(angle_between(model.field(s.current), b), 1e-12);
  EXPECT_LT(s.scale, 1.0);
}

TEST(CurrentLimits, HugeRequestsSaturateWithoutOverflow) {
  const FieldModel model = testing::coupled_model();
  const Vec3 b(1e300, -1e300, 1e299);
  const Saturation s = saturate(line_for(model, b), limits(20.0));
  EXPECT_TRUE(within_limits(s.current, limits(20.0)));
  EXPECT_LT(angle_between(model.field(s.current), b), 1e-9);
}

TEST(CurrentLimits, NonFiniteRequestGivesZeroCurrent) {
  const CurrentLine line{Vec3::Zero(), Vec3(std::nan(""), 1.0, 0.0)};
  const Saturation s = saturate(line, limits(20.0));
  EXPECT_EQ(s.current, Vec3::Zero());
  EXPECT_TRUE(s.saturated());
}

TEST(CurrentLimits, LimitsBelowTheOffsetCurrentsFallBackTowardZero) {
  // Derated so far that even cancelling the offset is not allowed: stay inside, give up on
  // the direction, and say so.
  const CurrentLine line{Vec3(0.5, 0.0, 0.0), Vec3(1.0, 1.0, 0.0)};
  const EndpointLimits tight{Vec3(0.2, 5.0, 5.0), Vec3(1.0, 1.0, 1.0), 100.0};
  const Saturation s = saturate(line, tight);
  EXPECT_FALSE(s.direction_kept);
  EXPECT_TRUE(within_limits(s.current, tight));
  EXPECT_NEAR(s.current.x(), 0.2, 1e-9);  // along the requested end point (1.5, 1, 0)
  EXPECT_NEAR(s.current.y(), 0.2 / 1.5, 1e-9);
}

TEST(CurrentLimits, RateLimitMovesAlongTheStraightLine) {
  const Vec3 rate(400.0, 400.0, 300.0);
  const Vec3 from(1.0, -1.0, 0.5);
  const Vec3 to(4.0, 2.0, -3.5);
  const Vec3 step = rate_limit(from, to, rate, 0.001);
  // The z channel binds: 4 A to go at 0.3 A per step; all channels share its factor.
  EXPECT_NEAR(std::abs(step.z() - from.z()), 0.3, 1e-9);
  EXPECT_LE(std::abs(step.z() - from.z()), 0.3);
  EXPECT_LT(angle_between(step - from, to - from), 1e-12);
  // Close enough: the target itself, exactly.
  EXPECT_EQ(rate_limit(from, to, rate, 1.0), to);
}

TEST(CurrentLimits, RampBetweenTwoFieldsOfOneDirectionKeepsIt) {
  // Currents of the fields s·b lie on one line (I is affine in s), so every step of the ramp
  // between two of them makes a field along b — the offset included.
  const FieldModel model = testing::coupled_model();
  const Vec3 b(0.002, -0.001, 0.0015);
  const Vec3 rate(400.0, 400.0, 300.0);
  Vec3 current = model.currents(0.2 * b);
  const Vec3 target = model.currents(b);
  int steps = 0;
  while (current != target) {
    const Vec3 next = rate_limit(current, target, rate, 1e-4);
    for (int k = 0; k < kChannels; ++k) EXPECT_LE(std::abs(next(k) - current(k)), rate(k) * 1e-4);
    current = next;
    EXPECT_LT(angle_between(model.field(current), b), 1e-12) << "step " << steps;
    ASSERT_LT(++steps, 1000);
  }
  EXPECT_GT(steps, 10);
}

}  // namespace
}  // namespace mmc::coil
