// Camera-to-table calibration from reference tags: sub-pixel fits, the camera centre recovered,
// the tag-height parallax exact, lens distortion removed, and bad set-ups reported.

#include "vision/table_calibration.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "tests/support/synthetic_lab.hpp"

namespace mmc::vision {
namespace {

using testing::LabOptions;
using testing::SyntheticLab;
using testing::lens_of;

TEST(TableCalibration, FitFromReferenceTagsHasSubPixelErrorAndFindsTheCamera) {
  const SyntheticLab lab(LabOptions{.cubes = 16, .seed = 11});
  const CalibrationFit fit = lab.calibrate();
  EXPECT_EQ(fit.used.size(), 6u);
  EXPECT_TRUE(fit.missing.empty());
  EXPECT_LT(fit.rms_px, 0.15);
  EXPECT_LT(fit.max_px, 0.4);
  ASSERT_TRUE(fit.calibration.camera_center().has_value());
  const Eigen::Vector3d error = *fit.calibration.camera_center() - lab.camera().center();
  EXPECT_LT(error.head<2>().norm(), 0.0005) << "m";
  EXPECT_LT(std::abs(error.z()), 0.0002) << "m";
  // Every reference corner maps back onto the table within a few micrometres.
  for (const ReferenceTag& r : lab.references()) {
    for (const Vec2& corner : reference_corners(r)) {
      const Vec2 pixel = lab.camera().project({corner.x(), corner.y(), 0.0});
      EXPECT_LT((fit.calibration.to_table(pixel, 0.0) - corner).norm(), 5e-6);
    }
  }
}

TEST(TableCalibration, TagHeightParallaxIsExactWithTheTrueGeometry) {
  const sim::PinholeCamera camera = sim::PinholeCamera::overhead(
      {.focal_px = 4800.0, .height_m = 0.3, .aim = {0.034, 0.026}, .tilt = 0.08, .yaw = -0.1});
  const TableCalibration c(camera.plane_to_image(0.0).inverse(), std::nullopt, camera.center());
  for (double h : {0.0, 0.002, 0.01}) {
    for (const Vec2& p : {Vec2(0.0, 0.0), Vec2(0.068, 0.052), Vec2(0.01, 0.04)}) {
      const Vec2 pixel = camera.project({p.x(), p.y(), h});
      EXPECT_NEAR((c.to_table(pixel, h) - p).norm(), 0.0, 1e-12);
      EXPECT_NEAR((c.to_image(p, h) - pixel).norm(), 0.0, 1e-9);
    }
  }
  // Ignoring the height misplaces a cube top 2 mm up by 2/300 of its distance from the nadir.
  const Vec2 far(0.068, 0.052);
  const Vec2 seen = c.to_table(camera.project({far.x(), far.y(), 0.002}), 0.0);
  EXPECT_NEAR((seen - far).norm(), (far - camera.center().head<2>()).norm() * 0.002 / 0.298, 1e-9);
}

TEST(TableCalibration, LensDistortionIsRemovedWhenTheLensModelIsGiven) {
  // Barrel distortion moving the frame corners by about 47 px.
  const SyntheticLab lab(LabOptions{.cubes = 12, .seed = 12, .distortion = {-2.0, 0.0, 0.0, 0.0, 0.0}});
  const CalibrationFit with_lens = lab.calibrate(true);
  EXPECT_LT(with_lens.rms_px, 0.15);
  const CalibrationFit without = lab.calibrate(false);
  EXPECT_GT(without.rms_px, 1.0) << "a pinhole homography cannot absorb the distortion";
  for (const ReferenceTag& r : lab.references()) {
    const Vec2 corner = reference_corners(r)[2];
    const Vec2 pixel = lab.camera().project({corner.x(), corner.y(), 0.0});
    EXPECT_NEAR((with_lens.calibration.to_image(corner, 0.0) - pixel).norm(), 0.0, 0.3);
    const Vec2 undistorted = with_lens.calibration.undistort({pixel})[0];
    EXPECT_LT((with_lens.calibration.to_table(undistorted, 0.0) - corner).norm(), 1e-5);
  }
}

TEST(TableCalibration, TooFewReferenceTagsIsAUserErrorNamingTheMissingOnes) {
  const SyntheticLab lab(LabOptions{.cubes = 12, .seed = 13});
  sim::CameraScene scene = lab.scene();
  scene.table_tags.resize(3);  // the other three are covered
  TagDetector detector{DetectorParams{}};
  const std::vector<TagDetection> found = detector.detect(lab.render(lab.truth(), scene));
  try {
    fit_table_calibration(found, lab.references(), lens_of(lab.camera(), false), std::nullopt);
    FAIL() << "three reference tags were accepted";
  } catch (const UserError& e) {
    const std::string message = e.what();
    for (std::size_t k = 3; k < 6; ++k) {
      EXPECT_NE(message.find(std::to_string(lab.references()[k].id)), std::string::npos) << message;
    }
  }
}

TEST(TableCalibration, AMirroredReferenceLayoutIsCaught) {
  const SyntheticLab lab(LabOptions{.cubes = 12, .seed = 14});
  TagDetector detector{DetectorParams{}};
  const std::vector<TagDetection> found = detector.detect(lab.render());
  std::vector<ReferenceTag> mirrored = lab.references();
  for (ReferenceTag& r : mirrored) r.pose = {{-r.pose.position.x(), r.pose.position.y()}, -r.pose.theta};
  EXPECT_THROW(fit_table_calibration(found, mirrored, lens_of(lab.camera(), false), std::nullopt), UserError);
}

}  // namespace
}  // namespace mmc::vision
