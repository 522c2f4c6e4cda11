#include "vision/frame_source_spec.hpp"

#include <opencv2/videoio.hpp>  // the CAP_* constants only

namespace mmc::vision {

std::optional<int> capture_api(const std::string& name) {
  if (name == "v4l2") return cv::CAP_V4L2;
  if (name == "gstreamer") return cv::CAP_GSTREAMER;
  if (name == "ffmpeg") return cv::CAP_FFMPEG;
  if (name == "any") return cv::CAP_ANY;
  return std::nullopt;
}

}  // namespace mmc::vision
