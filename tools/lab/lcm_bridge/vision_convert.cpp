#include "tools/lab/lcm_bridge/vision_convert.hpp"

#include <cstring>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "core/image_size.hpp"
#include "vision/image_file.hpp"

namespace mmc::lcm_bridge {

cv::Mat image_from_lcm(const camera_frame_t& f) {
  if (f.size != static_cast<std::int32_t>(f.data.size())) throw std::invalid_argument("camera frame: size does not match its data");
  if (const auto problem = image_size_problem(f.width, f.height)) throw std::invalid_argument("camera frame: " + *problem);
  if (f.encoding == camera_frame_t::ENCODING_JPEG) {
    // Before decoding: a small JPEG may claim a huge image.
    const auto stated = vision::stated_image_size(f.data);
    if (stated && (stated->width != f.width || stated->height != f.height)) {
      throw std::invalid_argument("camera frame: the JPEG is not width x height");
    }
    const int flags = f.pixel_format == camera_frame_t::PIXEL_GRAY8 ? cv::IMREAD_GRAYSCALE : cv::IMREAD_COLOR;
    // imdecode only reads its input; cv::Mat has no read-only view.
    cv::Mat image = cv::imdecode(cv::Mat(1, f.size, CV_8UC1, const_cast<std::uint8_t*>(f.data.data())), flags);
    if (image.empty()) throw std::invalid_argument("camera frame: the JPEG does not decode");
    if (image.cols != f.width || image.rows != f.height) throw std::invalid_argument("camera frame: the JPEG is not width x height");
    return image;
  }
  if (f.encoding != camera_frame_t::ENCODING_RAW) throw std::invalid_argument("camera frame: unknown encoding");
  int type = 0;
  int channels = 0;
  if (f.pixel_format == camera_frame_t::PIXEL_GRAY8) {
    type = CV_8UC1;
    channels = 1;
  } else if (f.pixel_format == camera_frame_t::PIXEL_BGR8) {
    type = CV_8UC3;
    channels = 3;
  } else {
    throw std::invalid_argument("camera frame: unknown pixel format");
  }
  if (f.width <= 0 || f.height <= 0 || f.stride < f.width * channels ||
      static_cast<std::int64_t>(f.stride) * f.height > f.size) {
    throw std::invalid_argument("camera frame: width, height and stride do not fit its data");
  }
  cv::Mat image(f.height, f.width, type);
  for (int row = 0; row < f.height; ++row) {
    std::memcpy(image.ptr(row), f.data.data() + static_cast<std::ptrdiff_t>(row) * f.stride,
                static_cast<std::size_t>(f.width * channels));
  }
  return image;
}

camera_frame_t to_lcm(const cv::Mat& image, Stamp stamp, const std::string& camera) {
  if (image.type() != CV_8UC1 && image.type() != CV_8UC3) {
    throw std::invalid_argument("camera frame: only 8-bit grey or BGR images are sent");
  }
  camera_frame_t f;
  f.utime = stamp.utime;
  f.seq = stamp.seq;
  f.camera = camera;
  f.width = image.cols;
  f.height = image.rows;
  f.stride = image.cols * image.channels();
  f.pixel_format = image.channels() == 1 ? camera_frame_t::PIXEL_GRAY8 : camera_frame_t::PIXEL_BGR8;
  f.encoding = camera_frame_t::ENCODING_RAW;
  f.data.resize(static_cast<std::size_t>(f.stride) * static_cast<std::size_t>(f.height));
  for (int row = 0; row < image.rows; ++row) {
    std::memcpy(f.data.data() + static_cast<std::ptrdiff_t>(row) * f.stride, image.ptr(row),
                static_cast<std::size_t>(f.stride));
  }
  f.size = static_cast<std::int32_t>(f.data.size());
  return f;
}

camera_frame_t to_lcm_jpeg(const cv::Mat& image, Stamp stamp, const std::string& camera, int quality) {
  if (quality < 1 || quality > 100) throw std::invalid_argument("camera frame: JPEG quality must be 1-100");
  camera_frame_t f = to_lcm(cv::Mat(1, 1, image.type()), stamp, camera);  // header fields and checks
  f.width = image.cols;
  f.height = image.rows;
  f.stride = 0;
  f.encoding = camera_frame_t::ENCODING_JPEG;
  if (!cv::imencode(".jpg", image, f.data, {cv::IMWRITE_JPEG_QUALITY, quality})) {
    throw std::invalid_argument("camera frame: JPEG encoding failed");
  }
  f.size = static_cast<std::int32_t>(f.data.size());
  return f;
}

tag_detections_t to_lcm(const std::vector<vision::TagDetection>& detections, Stamp stamp, Stamp frame,
                        const std::string& family, double detect_ms) {
  tag_detections_t m;
  m.utime = stamp.utime;
  m.seq = stamp.seq;
  m.frame_utime = frame.utime;
  m.frame_seq = frame.seq;
  m.family = family;
  m.detect_ms = detect_ms;
  for (const vision::TagDetection& d : detections) {
    tag_detection_t t;
    t.id = d.id;
    t.hamming = d.hamming;
    t.decision_margin = d.decision_margin;
    t.center[0] = d.center.x();
    t.center[1] = d.center.y();
    for (std::size_t k = 0; k < 4; ++k) {
      t.corners[k][0] = d.corners[k].x();
      t.corners[k][1] = d.corners[k].y();
    }
    m.detections.push_back(t);
  }
  m.num_detections = static_cast<std::int32_t>(m.detections.size());
  return m;
}

workspace_state_t to_lcm(const vision::FrameReport& report, Elevation elevation, Stamp stamp) {
  Configuration config = report.workspace.config;
  config.field.elevation = elevation;
  // Structures already name cubes by tag table row; the cubes themselves get their rows here.
  workspace_state_t m = to_lcm(config, report.workspace.structures, stamp);
  for (std::size_t k = 0; k < m.cubes.size(); ++k) {
    const vision::CubeTrack& track = report.tracks[k];
    cube_state_t& c = m.cubes[k];
    c.id = track.cube;
    c.age = track.age;
    c.misses = track.misses;
    c.quality = track.quality;
  }
  return m;
}

}  // namespace mmc::lcm_bridge
