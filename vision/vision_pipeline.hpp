#pragma once
// One frame in, the tracked workspace out: detect tags, turn them into cube poses, update the
// tracks, infer structures and the field azimuth. The LCM node, the benchmark and the tests all
// run this same pipeline.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "core/configuration.hpp"
#include "core/structures.hpp"
#include "vision/cube_poses.hpp"
#include "vision/cube_tracker.hpp"
#include "vision/tag_detector.hpp"
#include "vision/vision_json.hpp"
#include "vision/workspace_estimate.hpp"

namespace mmc::vision {

struct PipelineConfig {
  TagTable tags;
  CalibrationRecord calibration;
  DetectorSettings detector;  // its family must be the tag table's
  double tag_height = 0.0;    // cube-top tags above the reference plane, m
  TrackerParams tracking;
  ConnectionTolerance structures;
  Workspace workspace;
  double cube_radius = 0.0;
};

struct FrameReport {
  std::vector<TagDetection> detections;
  FrameObservations observations;
  TrackerUpdate tracking;
  std::vector<CubeTrack> tracks;  // after this frame, by ascending cube
  WorkspaceEstimate workspace;    // its cubes are `tracks`, in the same order
  double detect_ms = 0.0;  // wall time of the tag detector
};

class VisionPipeline {
 public:
  /// Throws mmc::UserError when the parts do not fit together (a tag height without a camera
  /// centre to correct it with, a tag family the detector is not set to).
  explicit VisionPipeline(PipelineConfig config);

  /// Throws mmc::UserError when the frame's size is not the calibration's.
  FrameReport process(const cv::Mat& image, std::int64_t utime);

  const PipelineConfig& config() const { return config_; }
  const std::vector<int>& reference_ids() const { return reference_ids_; }

 private:
  PipelineConfig config_;
  TagDetector detector_;
  CubeTracker tracker_;
  std::vector<int> reference_ids_;
  double last_azimuth_ = 0.0;  // kept while no cube is tracked
};

}  // namespace mmc::vision
