// The whole pipeline on synthetic frames: structures and field azimuth as the ground truth
// gives them, tracks kept through hidden tags and recovered, wrong tags rejected and counted.

#include "vision/vision_pipeline.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "tests/support/synthetic_lab.hpp"

namespace mmc::vision {
namespace {

using testing::LabOptions;
using testing::SyntheticLab;

constexpr std::int64_t kFrame = 100000;  // µs, 10 frames per second
constexpr double kDeg = radians(1.0);

const CubeTrack* track_of(const FrameReport& report, int cube) {
  for (const CubeTrack& t : report.tracks) {
    if (t.cube == cube) return &t;
  }
  return nullptr;
}

// The configuration after `frame` frames of every cube drifting at `velocity`.
Configuration drifted(const Configuration& start, const Vec2& velocity, int frame) {
  Configuration c = start;
  for (CubeState& cube : c.cubes) cube.pose.position += velocity * (frame * 1e-6 * kFrame);
  return c;
}

TEST(VisionPipeline, InfersTheStructuresAndAzimuthOfTheTruth) {
  for (const auto& [cubes, seed] : {std::pair{12, 21u}, std::pair{16, 22u}, std::pair{20, 23u}}) {
    SCOPED_TRACE(::testing::Message() << cubes << " cubes, seed " << seed);
    const SyntheticLab lab(LabOptions{.cubes = cubes, .seed = seed});
    VisionPipeline pipeline(lab.pipeline_config(lab.calibrate()));
    const FrameReport report = pipeline.process(lab.render(), 0);
    const std::vector<Structure> truth = find_structures(lab.truth());
    ASSERT_EQ(report.workspace.cube_ids.size(), static_cast<std::size_t>(cubes));
    ASSERT_EQ(report.workspace.structures.size(), truth.size());
    int multi_cube = 0;
    for (std::size_t k = 0; k < truth.size(); ++k) {
      const Structure& seen = report.workspace.structures[k];
      EXPECT_EQ(seen.cubes, truth[k].cubes);
      EXPECT_EQ(seen.cells, truth[k].cells);
      EXPECT_EQ(seen.shape, truth[k].shape);
      multi_cube += truth[k].cubes.size() > 1;
    }
    EXPECT_GE(multi_cube, 2) << "the scene should hold polyominoes, not only singles";
    // The field azimuth is the mean cube heading.
    double s = 0.0, c = 0.0;
    for (const CubeState& cube : lab.truth().cubes) {
      s += std::sin(cube.pose.theta);
      c += std::cos(cube.pose.theta);
    }
    ASSERT_TRUE(report.workspace.azimuth_estimated);
    EXPECT_NEAR(wrap_angle(report.workspace.config.field.azimuth - std::atan2(s, c)), 0.0, 0.5 * kDeg);
    EXPECT_NEAR(wrap_angle(report.workspace.config.field.azimuth - lab.truth().field.azimuth), 0.0, 3.0 * kDeg);
  }
}

TEST(VisionPipeline, HiddenOrMissingTagsKeepTheirTracksAndRecover) {
  const SyntheticLab lab(LabOptions{.cubes = 14, .seed = 31});
  VisionPipeline pipeline(lab.pipeline_config(lab.calibrate()));
  const Vec2 velocity(0.0008, -0.0005);  // m/s, a slow walk
  const double r = lab.truth().cube_radius;
  // Frames 6 to 10: cube 2 wholly hidden, cube 5 half hidden, cube 8's tag gone.
  for (int frame = 0; frame < 16; ++frame) {
    const Configuration truth = drifted(lab.truth(), velocity, frame);
    sim::CameraScene scene = lab.scene();
    const bool hidden = frame >= 6 && frame <= 10;
    if (hidden) {
      scene.occlusions = {{2, 1.0}, {5, 0.5}};
      scene.cube_tags[8] = -1;
    }
    const FrameReport report = pipeline.process(lab.render(truth, scene, 100 + frame), frame * kFrame);
    SCOPED_TRACE(::testing::Message() << "frame " << frame);
    ASSERT_EQ(report.tracks.size(), 14u) << "no track is lost";
    EXPECT_EQ(report.observations.tally.cubes, hidden ? 11 : 14);
    for (int cube : {2, 5, 8}) {
      const CubeTrack* t = track_of(report, cube);
      ASSERT_NE(t, nullptr);
      EXPECT_EQ(t->misses, hidden ? frame - 5 : 0) << "cube " << cube;
      const double error = (t->pose.position - truth.cubes[static_cast<std::size_t>(cube)].pose.position).norm() / r;
      // Coasting on the learnt velocity keeps the track near the cube; detections pull it back.
      EXPECT_LT(error, hidden ? 0.15 : 0.05) << "cube " << cube << ", position error in r_C";
    }
    EXPECT_EQ(report.workspace.structures.size(), find_structures(truth).size());
  }
}

TEST(VisionPipeline, ForeignCorruptedLowMarginAndDuplicateTagsAreRejectedAndCounted) {
  const SyntheticLab lab(LabOptions{.cubes = 12, .seed = 41});
  VisionPipeline pipeline(lab.pipeline_config(lab.calibrate()));
  pipeline.process(lab.render(), 0);  // every cube tracked
  sim::CameraScene scene = lab.scene();
  scene.cube_tags[2] = 400;                                  // a foreign tag, in no table
  scene.corruptions = {{4, (1u << 3) | (1u << 17)}};         // two bits flipped
  scene.cube_tags[6] = scene.cube_tags[7];                   // two cubes showing tag 7
  const FrameReport report = pipeline.process(lab.render(lab.truth(), scene), kFrame);
  const DetectionTally& t = report.observations.tally;
  EXPECT_EQ(t.unknown_id, 1);
  EXPECT_EQ(t.duplicate, 1);
  EXPECT_EQ(t.reference, 6);
  EXPECT_EQ(t.cubes, 9);  // 12 less the foreign, the corrupted and cube 6 (its tag is 7's)
  for (int cube : {2, 4, 6}) {
    EXPECT_TRUE(std::none_of(report.observations.cubes.begin(), report.observations.cubes.end(),
                             [&](const CubeObservation& o) { return o.cube == cube; }))
        << "cube " << cube;
    EXPECT_EQ(track_of(report, cube)->misses, 1) << "cube " << cube << " keeps its track";
  }
  const auto foreign = std::find_if(report.detections.begin(), report.detections.end(),
                                    [](const TagDetection& d) { return d.id == 400; });
  ASSERT_NE(foreign, report.detections.end());
  EXPECT_EQ(report.observations.verdicts[static_cast<std::size_t>(foreign - report.detections.begin())],
            Verdict::kUnknownId);

  PipelineConfig picky = lab.pipeline_config(lab.calibrate());
  picky.detector.min_decision_margin = 1000.0;
  VisionPipeline strict(picky);
  const FrameReport none = strict.process(lab.render(), 0);
  EXPECT_EQ(none.observations.tally.low_margin, 12);
  EXPECT_TRUE(none.tracks.empty());
}

TEST(VisionPipeline, MismatchedSetUpsAreUserErrors) {
  const SyntheticLab lab(LabOptions{.cubes = 12, .seed = 51});
  const CalibrationFit fit = lab.calibrate();
  VisionPipeline pipeline(lab.pipeline_config(fit));
  EXPECT_THROW(pipeline.process(cv::Mat(480, 640, CV_8UC1, cv::Scalar(0)), 0), UserError);

  PipelineConfig no_center = lab.pipeline_config(fit);
  no_center.calibration.calibration =
      TableCalibration(fit.calibration.image_to_table(), std::nullopt, std::nullopt);
  EXPECT_THROW(VisionPipeline{no_center}, UserError) << "a tag height needs the camera centre";
  no_center.tag_height = 0.0;
  EXPECT_NO_THROW(VisionPipeline{no_center});

  PipelineConfig other_family = lab.pipeline_config(fit);
  other_family.detector.params.family = "tagStandard41h12";
  EXPECT_THROW(VisionPipeline{other_family}, UserError);
}

}  // namespace
}  // namespace mmc::vision
