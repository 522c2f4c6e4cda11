#pragma once
// The vision of a recorded lab run, run again: every camera frame of the log (camera_frame_t)
// goes through a fresh vision pipeline — the lab's, or one with changed settings — and what
// it tracks is compared with what the vision node published for that frame (MMC_TAGS and
// MMC_STATE, matched by the frame's capture time), so a lab can check a detector or tracker
// setting against the runs it made before (`mmc replay --rerun vision`).
//
// Frames are processed in log order, the tracker carried from one to the next as in the node.
// The same pipeline on the same frames finds the same tags and tracks the same poses, bit for
// bit; a difference is the change's.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "vision/vision_pipeline.hpp"

namespace mmc::rerun {

/// One frame: recorded against rerun.
struct FrameComparison {
  std::int64_t frame_seq = 0;
  std::int64_t utime = 0;  // the frame's capture time
  bool recorded = false;   // the log holds the node's MMC_TAGS and MMC_STATE for it
  int recorded_tags = 0;   // detections (cube and reference tags)
  int rerun_tags = 0;
  int recorded_cubes = 0;  // cubes tracked
  int rerun_cubes = 0;
  bool same_structures = true;
  /// Largest distance between the two tracked positions of a cube tracked in both (r_C).
  double max_pose_difference = 0.0;

  bool same() const {
    return recorded && recorded_tags == rerun_tags && recorded_cubes == rerun_cubes && same_structures &&
           max_pose_difference == 0.0;
  }
};

struct VisionComparison {
  int frames = 0;
  int unrecorded = 0;  // frames without the node's messages in the log (not compared)
  int differing = 0;   // compared frames that are not the same
  int tags_differ = 0;
  int cubes_differ = 0;
  int structures_differ = 0;
  long recorded_tags = 0;  // over compared frames
  long rerun_tags = 0;
  double max_pose_difference = 0.0;  // r_C, over compared frames
  int rejected = 0;                  // frames the pipeline refused (a size not the calibration's)
  std::string first_rejection;
};

/// Runs `pipeline` on the frames of channel `channel` in `log`; `on_frame` sees every compared
/// frame. Throws UserError naming the log when it is not one.
VisionComparison rerun_vision(const std::filesystem::path& log, const vision::PipelineConfig& pipeline,
                              const std::string& channel, const std::function<void(const FrameComparison&)>& on_frame = {});

}  // namespace mmc::rerun
