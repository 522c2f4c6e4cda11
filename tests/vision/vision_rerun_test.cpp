// The vision of a recorded run processed again (tools/analysis/rerun/vision_rerun.hpp, mmc replay
// --rerun vision): a log of camera frames with what a vision node published for each, written
// here as the node writes them, gives the same tags and poses again with the same settings, and
// differences with changed ones.

#include <filesystem>

#include <gtest/gtest.h>
#include <mmc/camera_frame_t.hpp>
#include <mmc/tag_detections_t.hpp>
#include <mmc/workspace_state_t.hpp>

#include "tests/support/synthetic_lab.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/analysis/rerun/vision_rerun.hpp"
#include "tools/lab/lcm_bridge/vision_convert.hpp"
#include "tools/lab/lcm_log/event_log.hpp"

namespace mmc::rerun {
namespace {

// Five frames of a lab whose cubes drift east, each with the node's MMC_TAGS and MMC_STATE, and
// a sixth frame that the node's messages are missing for.
struct RecordedFrames {
  testing::TempDir dir;
  testing::SyntheticLab lab{testing::LabOptions{.cubes = 8, .seed = 5}};
  vision::PipelineConfig config = lab.pipeline_config(lab.calibrate());
  std::filesystem::path log = dir.path() / "lab.lcm";

  RecordedFrames() {
    lcm_log::EventLogWriter writer(log);
    vision::VisionPipeline node(config);
    for (int k = 0; k < 6; ++k) {
      Configuration moved = lab.truth();
      for (CubeState& c : moved.cubes) c.pose.position.x() += 1e-4 * k;
      const std::int64_t utime = 1'000'000 + 100'000 * k;
      const camera_frame_t frame = lcm_bridge::to_lcm_jpeg(lab.render(moved, lab.scene(), k + 1), {utime, k}, "test", 90);
      writer.write_message(frame.utime, "MMC_CAMERA", frame);
      if (k == 5) break;
      const vision::FrameReport report = node.process(lcm_bridge::image_from_lcm(frame), utime);
      writer.write_message(utime + 1, "MMC_TAGS", lcm_bridge::to_lcm(report.detections, {utime + 1, k}, {utime, k}, config.tags.family, 1.0));
      writer.write_message(utime, "MMC_STATE", lcm_bridge::to_lcm(report, Elevation::kNeutral, {utime, k}));
    }
  }
};

TEST(VisionRerun, TheSameSettingsFindTheSameTagsAndPosesBitForBit) {
  const RecordedFrames run;
  int seen = 0;
  const VisionComparison c = rerun_vision(run.log, run.config, "MMC_CAMERA", [&](const FrameComparison& f) {
    EXPECT_TRUE(f.same()) << "frame " << f.frame_seq;
    EXPECT_EQ(f.rerun_cubes, 8);
    ++seen;
  });
  EXPECT_EQ(c.frames, 6);
  EXPECT_EQ(c.unrecorded, 1);
  EXPECT_EQ(seen, 5);
  EXPECT_EQ(c.differing, 0);
  EXPECT_GT(c.recorded_tags, 5 * 8);  // cubes and reference tags
  EXPECT_EQ(c.rerun_tags, c.recorded_tags);
  EXPECT_EQ(c.max_pose_difference, 0.0);
}

TEST(VisionRerun, AChangedSettingShowsWhereItMovesThePoses) {
  const RecordedFrames run;
  vision::PipelineConfig changed = run.config;
  changed.tag_height += 0.001;  // the tags taken a millimetre higher: every pose moves
  const VisionComparison c = rerun_vision(run.log, changed, "MMC_CAMERA");
  EXPECT_EQ(c.differing, 5);
  EXPECT_GT(c.max_pose_difference, 0.01);
  EXPECT_EQ(c.tags_differ, 0);  // the detector is the same
}

TEST(VisionRerun, FramesOfAnotherSizeAreCountedNotFatal) {
  const RecordedFrames run;
  vision::PipelineConfig other = run.config;
  other.calibration.image_width += 16;
  const VisionComparison c = rerun_vision(run.log, other, "MMC_CAMERA");
  EXPECT_EQ(c.frames, 0);
  EXPECT_EQ(c.rejected, 6);
  EXPECT_FALSE(c.first_rejection.empty());
}

}  // namespace
}  // namespace mmc::rerun
