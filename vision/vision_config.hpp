#pragma once
// The configuration files of the vision tools.
//
// vision.json, for `mmc vision` (file paths are relative to the file's folder):
//   {
//     "lcm_url": "udpm://239.255.76.67:7667?ttl=1",         optional, LCM's default otherwise
//     "source": {"lcm": "MMC_CAMERA"}                        frames published by another node
//             | {"camera": {"device": "0", "width": 1280, "height": 1024, "fps": 30,
//                          "api": "v4l2"}}                  api optional (frame_source.hpp)
//             | {"video": "run.mp4"}
//             | {"images": {"path": "frames/", "fps": 10}},
//     "tag_table": "tags.json",
//     "calibration": "calibration.json",
//     "workspace": {"width": 0.078, "height": 0.062},
//     "cube_radius": 0.001,
//     "tag_height": 0.002,                                   tags above the reference plane
//     "detector": {...}, "tracking": {...}, "structures": {...},   optional (vision_json.hpp)
//     "overlay": {"path": "overlay.png", "period": 1.0}      optional debug picture, s between
//   }
//
// camera_setup.json, for `mmc calibrate-camera`:
//   {
//     "family": "tag36h11",
//     "reference_tags": [{"id": 580, "x": .., "y": .., "size": .., "theta": ..}, ...],
//     "lens": {...},                  optional, undistorts and recovers the camera centre
//     "camera_center": [x, y, z],     optional, measured by hand instead
//     "detector": {...}               optional
//   }

#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "vision/frame_source_spec.hpp"
#include "vision/vision_json.hpp"
#include "vision/vision_pipeline.hpp"

namespace mmc::vision {

/// Frames arriving as camera_frame_t messages on an LCM channel.
struct LcmFrameSpec {
  std::string channel = "MMC_CAMERA";
};
using VisionSourceSpec = std::variant<LcmFrameSpec, FrameSourceSpec>;

struct OverlaySpec {
  std::filesystem::path path;
  double period_s = 1.0;
};

struct VisionConfig {
  std::string lcm_url;  // empty: LCM's default
  VisionSourceSpec source;
  PipelineConfig pipeline;
  std::optional<OverlaySpec> overlay;
};

VisionConfig read_vision_config(const std::filesystem::path& path);

struct CalibrationSetup {
  std::vector<ReferenceTag> references;
  std::optional<LensModel> lens;
  std::optional<Eigen::Vector3d> camera_center;
  DetectorSettings detector;
};

CalibrationSetup read_calibration_setup(const std::filesystem::path& path);

}  // namespace mmc::vision
