#include "vision/vision_pipeline.hpp"

#include <chrono>
#include <string>

#include "core/error.hpp"

namespace mmc::vision {
namespace {

PipelineConfig checked(PipelineConfig config) {
  if (config.detector.params.family != config.tags.family) {
    throw UserError("vision: the detector looks for " + config.detector.params.family +
                    " tags but the tag table lists " + config.tags.family + " tags");
  }
  if (config.tag_height != 0.0) {
    const auto& center = config.calibration.calibration.camera_center();
    if (!center) {
      throw UserError("vision: tag_height is " + std::to_string(config.tag_height) +
                      " m but the calibration has no camera centre to correct it with (calibrate "
                      "with a lens model or a camera_center)");
    }
    if (!(config.tag_height < center->z())) {
      throw UserError("vision: tag_height " + std::to_string(config.tag_height) +
                      " m is not below the camera (" + std::to_string(center->z()) + " m)");
    }
  }
  return config;
}

}  // namespace

VisionPipeline::VisionPipeline(PipelineConfig config)
    : config_(checked(std::move(config))),
      detector_(config_.detector.params),
      tracker_(config_.tracking) {
  for (const ReferenceTag& r : config_.calibration.references) reference_ids_.push_back(r.id);
}

FrameReport VisionPipeline::process(const cv::Mat& image, std::int64_t utime) {
  const CalibrationRecord& calibration = config_.calibration;
  if (image.cols != calibration.image_width || image.rows != calibration.image_height) {
    throw UserError("vision: the frame is " + std::to_string(image.cols) + "x" +
                    std::to_string(image.rows) + " pixels but the calibration is for " +
                    std::to_string(calibration.image_width) + "x" +
                    std::to_string(calibration.image_height));
  }
  FrameReport report;
  const auto start = std::chrono::steady_clock::now();
  report.detections = detector_.detect(image);
  report.detect_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const PoseParams poses{config_.tag_height, config_.detector.min_decision_margin};
  report.observations = observe_cubes(report.detections, config_.tags, reference_ids_,
                                      calibration.calibration, poses);
  report.tracking = tracker_.update(utime, report.observations.cubes);
  report.tracks = tracker_.tracks();
  report.workspace = estimate_workspace(report.tracks, config_.workspace, config_.cube_radius,
                                        config_.structures, last_azimuth_);
  last_azimuth_ = report.workspace.config.field.azimuth;
  return report;
}

}  // namespace mmc::vision
