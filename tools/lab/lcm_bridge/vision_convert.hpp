#pragma once
// Conversions between LCM messages and the vision module's types: camera frames to and from
// images, tag detections, and the tracked workspace state.

#include <string>
#include <vector>

#include <mmc/camera_frame_t.hpp>
#include <mmc/tag_detections_t.hpp>
#include <mmc/workspace_state_t.hpp>
#include <opencv2/core.hpp>

#include "tools/lab/lcm_bridge/convert.hpp"
#include "vision/vision_pipeline.hpp"

namespace mmc::lcm_bridge {

/// The image a camera_frame_t carries (grey or BGR, raw or JPEG). Throws std::invalid_argument
/// when the message is inconsistent (sizes, formats, undecodable JPEG) or its image is larger
/// than kMaxImageSide a side (core/image_size.hpp).
cv::Mat image_from_lcm(const camera_frame_t& frame);
/// A raw (unencoded) camera_frame_t of an 8-bit grey or BGR image.
camera_frame_t to_lcm(const cv::Mat& image, Stamp stamp, const std::string& camera);
/// The same, JPEG-encoded at `quality` (1–100): a tenth of the bytes, which multicast LCM
/// delivers where a raw megapixel frame overflows the socket buffers of a busy receiver.
camera_frame_t to_lcm_jpeg(const cv::Mat& image, Stamp stamp, const std::string& camera, int quality);

/// The detections of one frame; `frame` stamps the frame they were found in.
tag_detections_t to_lcm(const std::vector<vision::TagDetection>& detections, Stamp stamp, Stamp frame,
                        const std::string& family, double detect_ms);

/// The tracked workspace of a processed frame: cube ids are tag table rows, with each track's
/// age, misses and quality.
workspace_state_t to_lcm(const vision::FrameReport& report, Elevation elevation, Stamp stamp);

}  // namespace mmc::lcm_bridge
