// Synthetic camera frames: the right pixels in the right places, the imaging effects as
// specified, decodable tags where the cubes are, and the same image for the same inputs.

#include "sim/render/camera_frame.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "vision/tag_detector.hpp"
#include "vision/tag_family.hpp"

namespace mmc::sim {
namespace {

constexpr double kR = 0.001;

Configuration table_with(std::vector<CubeState> cubes) {
  Configuration c;
  c.workspace = {0.07, 0.055};
  c.cube_radius = kR;
  c.cubes = std::move(cubes);
  return c;
}

PinholeCamera lab_camera(double tilt = 0.0, LensDistortion distortion = {}) {
  return PinholeCamera::overhead({.width = 1280, .height = 1024, .focal_px = 4800.0, .height_m = 0.3,
                                  .aim = {0.035, 0.0275}, .tilt = tilt, .distortion = distortion});
}

ImagingEffects no_effects() {
  ImagingEffects e;
  e.illumination_drop = 0.0;
  e.blur_sigma_px = 0.0;
  e.noise_sigma = 0.0;
  return e;
}

double grey_at(const cv::Mat& image, const Vec2& p) {
  return image.at<std::uint8_t>(static_cast<int>(std::lround(p.y())), static_cast<int>(std::lround(p.x())));
}

struct MeanStd {
  double mean;
  double std;
};
MeanStd region_stats(const cv::Mat& image, const cv::Rect& box) {
  cv::Scalar mean, std;
  cv::meanStdDev(image(box), mean, std);
  return {mean[0], std[0]};
}

TEST(CameraFrame, DrawsTheTagCellsTheTopFaceAndTheTableWhereTheyBelong) {
  const vision::TagFamily family("tag36h11");
  const Configuration config = table_with({{CubeType::kRed, {{0.035, 0.0275}, 0.3}, std::nullopt}});
  const PinholeCamera camera = lab_camera();
  CameraScene scene;
  scene.cube_tags = {7};
  const SceneShades shades;
  const cv::Mat frame = render_camera_frame(config, camera, family.family(), scene, no_effects(), shades);
  ASSERT_EQ(frame.type(), CV_8UC1);
  ASSERT_EQ(frame.cols, 1280);
  ASSERT_EQ(frame.rows, 1024);
  const Pose2& pose = config.cubes[0].pose;
  const auto top = [&](double s, double t) {  // a point of the top face, in units of r_C
    const Vec2 p = pose.to_world({s * kR, t * kR});
    return camera.project({p.x(), p.y(), 2.0 * kR});
  };
  // Cell (column 1, row 4) of the 10 × 10 tag is on the black border; (0, 4) is the quiet zone.
  EXPECT_NEAR(grey_at(frame, top(-0.7, 0.1)), shades.black, 1.0);
  EXPECT_NEAR(grey_at(frame, top(-0.9, 0.1)), shades.white, 1.0);
  const Vec2 beside = pose.to_world({3.0 * kR, 0.0});
  EXPECT_NEAR(grey_at(frame, camera.project({beside.x(), beside.y(), 0.0})), shades.table, 1.0);
  EXPECT_NEAR(grey_at(frame, {2.0, 2.0}), shades.outside, 1.0);  // beyond the walls
}

TEST(CameraFrame, TiltShowsACubeSideAndAnOcclusionHidesTheTag) {
  const vision::TagFamily family("tag36h11");
  // Seen from the south-west of it, the cube shows its south face below its top.
  const Configuration config = table_with({{CubeType::kBlue, {{0.045, 0.04}, 0.0}, std::nullopt}});
  const PinholeCamera camera = lab_camera(0.2);
  CameraScene scene;
  scene.cube_tags = {3};
  const SceneShades shades;
  const cv::Mat plain = render_camera_frame(config, camera, family.family(), scene, no_effects(), shades);
  const Vec2 side = camera.project({0.045, 0.04 - kR, kR});  // middle of the south face
  EXPECT_NEAR(grey_at(plain, side), shades.cube_side, 1.0);
  scene.occlusions = {{0, 1.0}};
  const cv::Mat hidden = render_camera_frame(config, camera, family.family(), scene, no_effects(), shades);
  EXPECT_NEAR(grey_at(hidden, camera.project({0.045, 0.04, 2.0 * kR})), shades.occluder, 1.0);
}

TEST(CameraFrame, NoiseAndIlluminationAreAsSpecified) {
  const vision::TagFamily family("tag36h11");
  const Configuration empty = table_with({});
  const PinholeCamera camera = lab_camera();
  const CameraScene scene;
  const SceneShades shades;
  ImagingEffects effects = no_effects();
  effects.noise_sigma = 3.0;
  effects.blur_sigma_px = 0.8;
  const cv::Mat noisy = render_camera_frame(empty, camera, family.family(), scene, effects, shades);
  const MeanStd flat = region_stats(noisy, {300, 300, 400, 300});
  EXPECT_NEAR(flat.mean, shades.table, 0.1);
  EXPECT_NEAR(flat.std, 3.0, 0.1) << "noise sigma in grey levels (quantisation adds ~0.3 %)";

  effects = no_effects();
  effects.illumination_drop = 0.3;
  const cv::Mat lit = render_camera_frame(empty, camera, family.family(), scene, effects, shades);
  for (int u : {100, 640, 1180}) {
    const double gain = 1.0 - 0.3 * u / 1279.0;  // light falls toward the right
    EXPECT_NEAR(lit.at<std::uint8_t>(500, u), shades.table * gain, 0.5 + 1e-9) << "column " << u;
  }
}

TEST(CameraFrame, SameInputsGiveTheSameImageAndTheSeedChangesTheNoise) {
  const vision::TagFamily family("tag36h11");
  const Configuration config = table_with({{CubeType::kRed, {{0.02, 0.02}, 1.0}, std::nullopt},
                                           {CubeType::kBlue, {{0.05, 0.03}, -2.0}, std::nullopt}});
  const PinholeCamera camera = lab_camera(0.05);
  CameraScene scene;
  scene.cube_tags = {0, 1};
  ImagingEffects effects;
  const cv::Mat a = render_camera_frame(config, camera, family.family(), scene, effects);
  const cv::Mat b = render_camera_frame(config, camera, family.family(), scene, effects);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  effects.noise_seed = 2;
  const cv::Mat c = render_camera_frame(config, camera, family.family(), scene, effects);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 0.0);
}

TEST(CameraFrame, TagsDecodeWhereTheCubesAreForBothFamiliesAndThroughADistortingLens) {
  const std::vector<CubeState> cubes = {{CubeType::kRed, {{0.01, 0.01}, 0.5}, std::nullopt},
                                        {CubeType::kBlue, {{0.06, 0.045}, -1.2}, std::nullopt},
                                        {CubeType::kRed, {{0.035, 0.03}, 3.0}, std::nullopt}};
  const Configuration config = table_with(cubes);
  for (const char* name : {"tag36h11", "tagStandard41h12"}) {
    for (bool distorted : {false, true}) {
      SCOPED_TRACE(::testing::Message() << name << (distorted ? " with distortion" : ""));
      const vision::TagFamily family(name);
      const PinholeCamera camera = lab_camera(0.05, distorted ? LensDistortion{-2.0, 0, 0, 0, 0} : LensDistortion{});
      CameraScene scene;
      scene.cube_tags = {11, 222, 333};
      const cv::Mat frame = render_camera_frame(config, camera, family.family(), scene);
      vision::DetectorParams params;
      params.family = name;
      params.decimation = 1.0;
      params.min_white_black_diff = 40;
      vision::TagDetector detector(params);
      const std::vector<vision::TagDetection> found = detector.detect(frame);
      ASSERT_EQ(found.size(), 3u);
      for (std::size_t k = 0; k < 3; ++k) {
        const int cube = found[k].id == 11 ? 0 : (found[k].id == 222 ? 1 : 2);
        // The tag centre appears where the camera projects the top face's centre (the lens
        // bends lines, so a distorted tag is not exactly a quad: allow a little more).
        EXPECT_NEAR((found[k].center - cube_top_center_in_image(config, camera, cube)).norm(), 0.0,
                    distorted ? 0.3 : 0.15);
      }
    }
  }
}

TEST(CameraFrame, SceneMismatchesAreUserErrors) {
  const vision::TagFamily family("tag36h11");
  const Configuration config = table_with({{CubeType::kRed, {{0.02, 0.02}, 0.0}, std::nullopt}});
  CameraScene scene;
  EXPECT_THROW(render_camera_frame(config, lab_camera(), family.family(), scene), UserError);
  scene.cube_tags = {family.size()};
  EXPECT_THROW(render_camera_frame(config, lab_camera(), family.family(), scene), UserError);
  scene.cube_tags = {1};
  scene.occlusions = {{4, 0.5}};
  EXPECT_THROW(render_camera_frame(config, lab_camera(), family.family(), scene), UserError);
}

}  // namespace
}  // namespace mmc::sim
