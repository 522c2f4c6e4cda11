// What the simulated camera gets wrong: latency, pose noise and missed tags, seeded.

#include "tools/lab/sim_node/camera_errors.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace mmc::sim_node {
namespace {

Configuration at_x(double x) {
  Configuration c;
  c.workspace = {0.05, 0.05};
  c.cube_radius = 0.001;
  c.cubes = {{CubeType::kRed, {{x, 0.02}, 0.0}, std::nullopt}, {CubeType::kBlue, {{0.03, 0.03}, 0.0}, std::nullopt}};
  return c;
}

TEST(CameraErrors, APerfectCameraShowsTheTableAsItIs) {
  CameraErrors camera({});
  EXPECT_FALSE(camera.has_latency());
  const SeenTable seen = camera.frame(2.0, at_x(0.01));
  EXPECT_EQ(seen.config, at_x(0.01));
  EXPECT_EQ(seen.time, 2.0);
  EXPECT_EQ(seen.hidden, std::vector<bool>(2, false));
}

TEST(CameraErrors, LatencyShowsTheTableAsItWasThatLongBefore) {
  lab::CameraErrors errors;
  errors.latency = 0.1;
  CameraErrors camera(errors);
  ASSERT_TRUE(camera.has_latency());
  for (int k = 0; k <= 60; ++k) camera.record(k / 60.0, at_x(0.01 + 0.0001 * k));
  const SeenTable seen = camera.frame(1.0, at_x(0.99));
  EXPECT_NEAR(seen.time, 0.9, 1.0 / 60.0);
  EXPECT_LE(seen.time, 0.9);
  EXPECT_NEAR(seen.config.cubes[0].pose.position.x(), 0.01 + 0.0001 * 54, 1e-12);
  // Early in the run the oldest state is all there is.
  CameraErrors early(errors);
  early.record(0.0, at_x(0.02));
  EXPECT_EQ(early.frame(0.02, at_x(0.03)).config, at_x(0.02));
}

TEST(CameraErrors, NoiseAndMissesHaveTheirSizeAndFollowTheSeed) {
  lab::CameraErrors errors;
  errors.pose_noise = 5e-5;
  errors.dropped = 0.2;
  errors.seed = 7;
  CameraErrors camera(errors);
  CameraErrors again(errors);
  double sum_squares = 0.0;
  int misses = 0;
  const int frames = 2000;
  for (int k = 0; k < frames; ++k) {
    const SeenTable seen = camera.frame(k * 0.1, at_x(0.01));
    const SeenTable twin = again.frame(k * 0.1, at_x(0.01));
    ASSERT_EQ(seen.config, twin.config);
    ASSERT_EQ(seen.hidden, twin.hidden);
    const Vec2 off = seen.config.cubes[0].pose.position - Vec2(0.01, 0.02);
    sum_squares += off.squaredNorm();
    misses += seen.hidden[0] + seen.hidden[1];
  }
  EXPECT_NEAR(std::sqrt(sum_squares / (2.0 * frames)), 5e-5, 0.3e-5);  // per axis
  EXPECT_NEAR(misses / (2.0 * frames), 0.2, 0.03);
}

}  // namespace
}  // namespace mmc::sim_node
