#pragma once
// The vision LCM node (`mmc vision --config vision.json`): AprilTag tracking of the cubes.
//
//   in:  frames from the configured source: a camera, a video, a directory of images, or
//        camera_frame_t messages (MMC_CAMERA in a sim lab) (vision/vision_config.hpp)
//        MMC_FIELD_CMD (field_cmd_t): the field's elevation, which a camera cannot see
//   out: MMC_TAGS (tag_detections_t) every frame's tag detections
//        MMC_STATE (workspace_state_t) the tracked workspace, stamped with the frame's capture
//        time (the time its poses are for)
//        MMC_HEARTBEAT as "vision"; a rejected frame sets it to WARN and is counted
//
// A bad frame is counted and reported, never the end of the node. SIGINT/SIGTERM, the end of
// a recording or max_frames ends the run with a summary.

#include <ostream>

#include "vision/vision_config.hpp"

namespace mmc::vision_node {

/// Runs until stopped; `max_frames` < 0 for no limit. Writes its summary to `log`. Throws
/// UserError when LCM or the frame source cannot be opened.
void run_vision_node(const vision::VisionConfig& config, long max_frames, std::ostream& log);

}  // namespace mmc::vision_node
