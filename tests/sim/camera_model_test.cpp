// The pinhole camera: where table points appear, as the geometry of the mount says.

#include "sim/render/camera_model.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace mmc::sim {
namespace {

Vec2 apply(const Eigen::Matrix3d& h, const Vec2& p) {
  const Eigen::Vector3d q = h * Eigen::Vector3d(p.x(), p.y(), 1.0);
  return {q.x() / q.z(), q.y() / q.z()};
}

TEST(PinholeCamera, NadirViewMapsNorthUpAndEastRightAtTheFocalScale) {
  const PinholeCamera camera = PinholeCamera::overhead(
      {.width = 1280, .height = 1024, .focal_px = 4800.0, .height_m = 0.3, .aim = {0.03, 0.02}});
  const Vec2 centre = camera.project({0.03, 0.02, 0.0});
  EXPECT_NEAR(centre.x(), 639.5, 1e-9);  // the principal point, OpenCV convention
  EXPECT_NEAR(centre.y(), 511.5, 1e-9);
  const Vec2 east = camera.project({0.031, 0.02, 0.0}) - centre;
  const Vec2 north = camera.project({0.03, 0.021, 0.0}) - centre;
  EXPECT_NEAR(east.x(), 4800.0 * 0.001 / 0.3, 1e-9);  // 16 px per mm, to the right
  EXPECT_NEAR(east.y(), 0.0, 1e-9);
  EXPECT_NEAR(north.y(), -16.0, 1e-9);  // up in the image
  // Higher points are nearer the camera: 2 mm up, 0.67 % farther from the principal point.
  const Vec2 raised = camera.project({0.031, 0.02, 0.002}) - centre;
  EXPECT_NEAR(raised.x(), 16.0 * 0.3 / 0.298, 1e-9);
  EXPECT_NEAR(camera.center().z(), 0.3, 1e-12);
}

TEST(PinholeCamera, TiltedCameraSitsSouthOfItsAimAndPlaneHomographyAgreesWithProjection) {
  const double tilt = 0.1;
  const PinholeCamera camera = PinholeCamera::overhead(
      {.focal_px = 4000.0, .height_m = 0.25, .aim = {0.04, 0.03}, .tilt = tilt, .yaw = 0.2});
  EXPECT_NEAR(camera.center().z(), 0.25, 1e-12);
  EXPECT_NEAR((camera.center().head<2>() - Vec2(0.04, 0.03)).norm(), 0.25 * std::tan(tilt), 1e-12);
  const Vec2 aim = camera.project({0.04, 0.03, 0.0});
  EXPECT_NEAR(aim.x(), camera.intrinsics().cx, 1e-9);
  EXPECT_NEAR(aim.y(), camera.intrinsics().cy, 1e-9);
  for (double z : {0.0, 0.002}) {
    const Eigen::Matrix3d h = camera.plane_to_image(z);
    for (const Vec2& p : {Vec2(0.01, 0.01), Vec2(0.07, 0.05), Vec2(0.04, 0.0)}) {
      EXPECT_NEAR((apply(h, p) - camera.project({p.x(), p.y(), z})).norm(), 0.0, 1e-9);
    }
  }
}

TEST(PinholeCamera, UndistortInvertsDistort) {
  const PinholeCamera camera = PinholeCamera::overhead(
      {.focal_px = 1500.0, .distortion = {-0.25, 0.08, 0.001, -0.0005, 0.0}});
  ASSERT_TRUE(camera.distorts());
  for (const Vec2& p : {Vec2(0.0, 0.0), Vec2(1279.0, 1023.0), Vec2(100.0, 900.0), Vec2(640.0, 10.0)}) {
    const Vec2 distorted = camera.distort(p);
    EXPECT_NEAR((camera.undistort(distorted) - p).norm(), 0.0, 1e-6);
  }
  // Barrel distortion pulls the corners in.
  EXPECT_GT(camera.distort({0.0, 0.0}).x(), 1.0);
}

}  // namespace
}  // namespace mmc::sim
