#pragma once
// A debug picture of one processed frame, for a human checking the pipeline: every detection
// outlined and labelled with its id (green: a cube, blue: a reference tag, red: rejected), every
// track's centre and heading (an arrow toward the cube's north face; orange while predicted
// through missed detections), lines joining the cubes of each structure, and a summary line.

#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/vision_pipeline.hpp"

namespace mmc::vision {

/// A BGR copy of `image` with the overlay drawn on it (the input is not touched).
cv::Mat draw_overlay(const cv::Mat& image, const FrameReport& report, const PipelineConfig& config);

/// A BGR copy of a calibration frame with the reference tags outlined (blue: used by the fit)
/// and every reference corner where the fitted calibration puts it (a magenta cross), with the
/// reprojection error.
cv::Mat draw_calibration_overlay(const cv::Mat& image, const std::vector<TagDetection>& detections,
                                 const CalibrationFit& fit, const std::vector<ReferenceTag>& references);

/// Writes an image in the format its extension names (.png, .jpg, ...), atomically (through a
/// temporary file and a rename). Throws mmc::UserError naming the file when it cannot.
void write_image_file(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace mmc::vision
