#include "vision/tag_detector.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <tuple>

#include <opencv2/imgproc.hpp>

#include "core/error.hpp"

namespace mmc::vision {
namespace {

// AprilTag's pixel (0, 0) covers [0, 1]²; OpenCV's is centred on (0, 0).
constexpr double kAprilTagToOpenCv = -0.5;

Vec2 to_opencv(const double p[2]) { return {p[0] + kAprilTagToOpenCv, p[1] + kAprilTagToOpenCv}; }

}  // namespace

std::optional<std::string> check(const DetectorParams& p) {
  // AprilTag needs a few pixels per tag after decimation; beyond 32 it reads past its images.
  if (!(p.decimation >= 1.0 && p.decimation <= 32.0)) return "decimation must be from 1 to 32";
  if (p.threads < 1 || p.threads > 64) return "threads must be from 1 to 64";
  if (p.max_hamming < 0 || p.max_hamming > 2) return "max_hamming must be 0, 1 or 2";
  if (p.min_white_black_diff < 0 || p.min_white_black_diff > 255) {
    return "min_white_black_diff must be within 0..255";
  }
  if (!(p.sharpening >= 0.0)) return "sharpening must not be negative";
  return std::nullopt;
}

int min_image_side(const DetectorParams& params) {
  return static_cast<int>(std::ceil(kMinQuadImageSide * params.decimation));
}

TagDetector::TagDetector(const DetectorParams& params)
    : params_(params), family_(params.family), detector_(apriltag_detector_create(), apriltag_detector_destroy) {
  if (const auto problem = check(params)) throw UserError("AprilTag detector: " + *problem);
  apriltag_detector_t& d = *detector_;
  d.quad_decimate = static_cast<float>(params.decimation);
  d.quad_sigma = static_cast<float>(params.blur_sigma);
  d.nthreads = params.threads;
  d.refine_edges = params.refine_edges;
  d.decode_sharpening = params.sharpening;
  d.qtp.min_white_black_diff = params.min_white_black_diff;
  apriltag_detector_add_family_bits(&d, family_.get(), params.max_hamming);
}

std::vector<TagDetection> TagDetector::detect(const cv::Mat& image) {
  if (image.type() != CV_8UC1 && image.type() != CV_8UC3) {
    throw UserError("AprilTag detector: frames must be 8-bit grey or BGR images");
  }
  if (const int side = min_image_side(params_); image.cols < side || image.rows < side) {
    std::ostringstream what;
    what << "AprilTag detector: the image is " << image.cols << "x" << image.rows << " px; it must be at least "
         << side << " px a side (" << kMinQuadImageSide << " px after decimation by " << params_.decimation
         << ") to show a tag";
    throw UserError(what.str());
  }
  if (image.type() == CV_8UC1) {
    image.copyTo(grey_);
  } else {
    cv::cvtColor(image, grey_, cv::COLOR_BGR2GRAY);
  }
  image_u8_t view{grey_.cols, grey_.rows, static_cast<int32_t>(grey_.step[0]), grey_.data};
  using Detections = std::unique_ptr<zarray_t, void (*)(zarray_t*)>;
  const Detections found(apriltag_detector_detect(detector_.get(), &view), apriltag_detections_destroy);

  std::vector<TagDetection> tags;
  tags.reserve(static_cast<std::size_t>(zarray_size(found.get())));
  for (int i = 0; i < zarray_size(found.get()); ++i) {
    apriltag_detection_t* det = nullptr;
    zarray_get(found.get(), i, &det);
    TagDetection t;
    t.id = det->id;
    t.hamming = det->hamming;
    t.decision_margin = det->decision_margin;
    t.center = to_opencv(det->c);
    for (std::size_t k = 0; k < 4; ++k) t.corners[k] = to_opencv(det->p[k]);
    tags.push_back(t);
  }
  // With several threads AprilTag's output order varies; results must not.
  std::sort(tags.begin(), tags.end(), [](const TagDetection& a, const TagDetection& b) {
    return std::tie(a.id, a.center.x(), a.center.y()) < std::tie(b.id, b.center.x(), b.center.y());
  });
  return tags;
}

}  // namespace mmc::vision
