#pragma once
// A debug picture of one processed frame, for a human checking the pipeline: every detection
// outlined and labelled with its id (green: a cube, blue: a reference tag, red: rejected), every
// track's centre and heading (an arrow toward the cube's north face; orange while predicted
// through missed detections), lines joining the cubes of each structure, and a summary line.

#include <opencv2/core.hpp>

#include "vision/vision_pipeline.hpp"

namespace mmc::vision {

/// A BGR copy of `image` with the overlay drawn on it (the input is not touched).
cv::Mat draw_overlay(const cv::Mat& image, const FrameReport& report, const PipelineConfig& config);

}  // namespace mmc::vision
