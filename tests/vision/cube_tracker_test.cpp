// The per-cube α–β tracker: follows motion, predicts through missed detections, gates jumps the
// cube cannot make, drops lost tracks and restarts them, and reports age and quality.

#include "vision/cube_tracker.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace mmc::vision {
namespace {

constexpr std::int64_t kFrame = 100000;  // µs: 10 frames per second

CubeObservation seen(int cube, Vec2 p, double theta = 0.0) {
  return {cube, CubeType::kRed, {p, theta}, 100.0};
}

const CubeTrack& track_of(const CubeTracker& t, int cube) {
  for (const CubeTrack& k : t.tracks()) {
    if (k.cube == cube) return k;
  }
  throw std::logic_error("no track");
}

TEST(CubeTracker, LearnsAConstantVelocityAndPredictsThroughMisses) {
  CubeTracker tracker{TrackerParams{}};
  const Vec2 v(0.002, -0.001);  // m/s
  for (int k = 0; k < 30; ++k) tracker.update(k * kFrame, {seen(0, Vec2(0.01, 0.02) + v * (k * 0.1))});
  EXPECT_NEAR((track_of(tracker, 0).velocity.linear - v).norm(), 0.0, 1e-6);
  // Five frames unseen: the track coasts on, counting misses and losing quality.
  const double quality_before = track_of(tracker, 0).quality;
  for (int k = 30; k < 35; ++k) tracker.update(k * kFrame, {});
  const CubeTrack& coasting = track_of(tracker, 0);
  EXPECT_EQ(coasting.misses, 5);
  EXPECT_EQ(coasting.age, 34);
  EXPECT_LT(coasting.quality, quality_before);
  EXPECT_NEAR((coasting.pose.position - (Vec2(0.01, 0.02) + v * 3.4)).norm(), 0.0, 1e-6);
  tracker.update(35 * kFrame, {seen(0, Vec2(0.01, 0.02) + v * 3.5)});
  EXPECT_EQ(track_of(tracker, 0).misses, 0);
}

// Stamps come from outside: the extremes of int64 must neither overflow (UBSan) nor leave a
// track at a position that is not a number.
TEST(CubeTracker, StampsAtTheEndsOfTheirRangeLeaveTheTracksFinite) {
  CubeTracker tracker{TrackerParams{}};
  for (const std::int64_t utime : {std::int64_t{1'700'000'000'000'000}, std::numeric_limits<std::int64_t>::min(),
                                   std::numeric_limits<std::int64_t>::max(), std::int64_t{0}}) {
    tracker.update(utime, {seen(0, Vec2(0.01, 0.02))});
    ASSERT_EQ(tracker.tracks().size(), 1u);
    EXPECT_TRUE(std::isfinite(track_of(tracker, 0).pose.position.x())) << utime;
    EXPECT_TRUE(std::isfinite(track_of(tracker, 0).velocity.linear.norm())) << utime;
  }
}

TEST(CubeTracker, DropsATrackAfterMaxMissesAndStartsAFreshOne) {
  TrackerParams params;
  params.max_misses = 3;
  CubeTracker tracker(params);
  tracker.update(0, {seen(4, {0.03, 0.03})});
  for (int k = 1; k <= 3; ++k) {
    tracker.update(k * kFrame, {});
    ASSERT_EQ(tracker.tracks().size(), 1u) << "frame " << k;
  }
  const TrackerUpdate dropped = tracker.update(4 * kFrame, {});
  EXPECT_EQ(dropped.dropped, 1);
  EXPECT_TRUE(tracker.tracks().empty());
  const TrackerUpdate restarted = tracker.update(5 * kFrame, {seen(4, {0.05, 0.01})});
  EXPECT_EQ(restarted.started, 1);
  EXPECT_EQ(track_of(tracker, 4).age, 0);
  EXPECT_EQ(track_of(tracker, 4).pose.position, Vec2(0.05, 0.01));
}

TEST(CubeTracker, GatesJumpsBeyondThePhysicallyPossible) {
  TrackerParams params;
  params.max_speed = 0.01;       // 1 mm per frame at most
  params.gate_distance = 0.0005;
  CubeTracker tracker(params);
  for (int k = 0; k < 5; ++k) tracker.update(k * kFrame, {seen(1, {0.02, 0.02})});
  // A 5 mm jump in one frame is a misread: rejected, the track stays put.
  const TrackerUpdate jump = tracker.update(5 * kFrame, {seen(1, {0.025, 0.02})});
  EXPECT_EQ(jump.outliers, 1);
  EXPECT_EQ(track_of(tracker, 1).misses, 1);
  EXPECT_NEAR((track_of(tracker, 1).pose.position - Vec2(0.02, 0.02)).norm(), 0.0, 1e-9);
  // A 1 mm step is within reach and accepted.
  const TrackerUpdate step = tracker.update(6 * kFrame, {seen(1, {0.021, 0.02})});
  EXPECT_EQ(step.outliers, 0);
  EXPECT_EQ(track_of(tracker, 1).misses, 0);
  // A half-turn flip of the heading in one frame is gated too.
  const TrackerUpdate flip = tracker.update(7 * kFrame, {seen(1, {0.021, 0.02}, kPi)});
  EXPECT_EQ(flip.outliers, 1);
}

TEST(CubeTracker, WidensTheGateWithTheTimeACubeWasUnseen) {
  TrackerParams params;
  params.max_speed = 0.01;
  params.gate_distance = 0.0005;
  params.max_misses = 20;
  CubeTracker tracker(params);
  for (int k = 0; k < 5; ++k) tracker.update(k * kFrame, {seen(2, {0.02, 0.02})});
  for (int k = 5; k < 15; ++k) tracker.update(k * kFrame, {});
  // Unseen for a second, the cube may have gone 10 mm: 5 mm away is accepted.
  const TrackerUpdate back = tracker.update(15 * kFrame, {seen(2, {0.025, 0.02})});
  EXPECT_EQ(back.outliers, 0);
  EXPECT_EQ(track_of(tracker, 2).misses, 0);
}

TEST(CubeTracker, HeadingsFilterAcrossTheHalfTurnWrap) {
  CubeTracker tracker{TrackerParams{}};
  for (int k = 0; k < 20; ++k) {
    const double theta = wrap_angle(kPi - 0.05 + 0.01 * k);  // crosses +π to −π
    tracker.update(k * kFrame, {seen(0, {0.02, 0.02}, theta)});
  }
  const CubeTrack& t = track_of(tracker, 0);
  EXPECT_NEAR(wrap_angle(t.pose.theta - wrap_angle(kPi - 0.05 + 0.19)), 0.0, 1e-3);
  EXPECT_NEAR(t.velocity.angular, 0.1, 1e-3);  // rad/s
}

TEST(CubeTracker, QualityRisesWithDetectionsAndTracksAreSortedByCube) {
  CubeTracker tracker{TrackerParams{}};
  tracker.update(0, {seen(5, {0.04, 0.04}), seen(2, {0.01, 0.01})});
  ASSERT_EQ(tracker.tracks().size(), 2u);
  EXPECT_EQ(tracker.tracks()[0].cube, 2);
  EXPECT_EQ(tracker.tracks()[1].cube, 5);
  const double first = tracker.tracks()[0].quality;
  for (int k = 1; k < 30; ++k) tracker.update(k * kFrame, {seen(5, {0.04, 0.04}), seen(2, {0.01, 0.01})});
  EXPECT_GT(tracker.tracks()[0].quality, 0.95);
  EXPECT_LT(first, 0.2);
}

TEST(CubeTracker, ParametersOutOfRangeAreUserErrors) {
  TrackerParams p;
  p.position_gain = 0.0;
  EXPECT_THROW(CubeTracker{p}, UserError);
  p = {};
  p.max_misses = -1;
  EXPECT_THROW(CubeTracker{p}, UserError);
  p = {};
  p.gate_distance = 0.0;
  EXPECT_THROW(CubeTracker{p}, UserError);
}

}  // namespace
}  // namespace mmc::vision
