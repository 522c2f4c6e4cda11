#include "sim/video.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>

#include <opencv2/videoio.hpp>
#include <opencv2/videoio/registry.hpp>

#include "core/error.hpp"

namespace mmc::sim {
namespace {

struct Container {
  int backend = 0;
  int fourcc = 0;
  const char* codec = "";
  const char* backend_name = "";
};

Container container_for(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".mp4") return {cv::CAP_FFMPEG, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), "mp4v", "FFmpeg"};
  if (ext == ".avi") return {cv::CAP_OPENCV_MJPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), "MJPG", "MJPEG"};
  throw UserError(path.string() + ": a video file must end in .mp4 (MPEG-4) or .avi (Motion JPEG)");
}

}  // namespace

VideoRecorder::VideoRecorder(const std::filesystem::path& path, cv::Size frame_size, double fps)
    : path_(path), frame_size_(frame_size), fps_(fps) {
  if (frame_size.width <= 0 || frame_size.height <= 0 || !(fps > 0.0) || !std::isfinite(fps)) {
    throw std::invalid_argument("VideoRecorder: the frame size and frame rate must be positive");
  }
  const Container container = container_for(path);
  if (!cv::videoio_registry::hasBackend(static_cast<cv::VideoCaptureAPIs>(container.backend))) {
    throw UserError(path.string() + ": this OpenCV has no " + container.backend_name +
                    " video backend for the " + container.codec + " codec; write a " +
                    (container.backend == cv::CAP_FFMPEG ? ".avi" : ".mp4") + " file instead");
  }
  if (container.backend == cv::CAP_FFMPEG && (frame_size.width % 2 != 0 || frame_size.height % 2 != 0)) {
    throw UserError(path.string() + ": MPEG-4 video needs an even frame width and height, not " +
                    std::to_string(frame_size.width) + "x" + std::to_string(frame_size.height) + " px");
  }
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  if (!std::filesystem::is_directory(folder)) {
    throw UserError(path.string() + ": cannot write a video there, the folder " + folder.string() +
                    " does not exist");
  }
  writer_ = std::make_unique<cv::VideoWriter>(path.string(), container.backend, container.fourcc, fps,
                                              frame_size, true);
  if (!writer_->isOpened()) {
    throw UserError(path.string() + ": cannot open for writing as a " + container.codec + " video (" +
                    std::to_string(frame_size.width) + "x" + std::to_string(frame_size.height) + " px)");
  }
}

VideoRecorder::~VideoRecorder() { writer_->release(); }

void VideoRecorder::write(const cv::Mat& frame) {
  if (frame.size() != frame_size_ || frame.type() != CV_8UC3) {
    throw std::invalid_argument("VideoRecorder::write: " + path_.string() + " takes 8-bit BGR frames of " +
                                std::to_string(frame_size_.width) + "x" + std::to_string(frame_size_.height) +
                                " px");
  }
  writer_->write(frame);
  ++frames_;
}

ConfigurationVideo::ConfigurationVideo(const std::filesystem::path& path, const Workspace& workspace,
                                       VideoOptions options)
    : options_(std::move(options)),
      recorder_(path, layout_picture(workspace, options_.picture.width).size, options_.fps) {
  if (!(options_.speedup > 0.0) || !(options_.trace_spacing > 0.0)) {
    throw std::invalid_argument("ConfigurationVideo: speedup and trace spacing must be positive");
  }
}

void ConfigurationVideo::record(double time, const Configuration& config, const PictureText& text) {
  if (time < last_time_) {
    throw std::invalid_argument("ConfigurationVideo::record: time went backwards");
  }
  last_time_ = time;
  if (options_.traces) overlay_.traces.append(config, options_.trace_spacing * config.cube_radius);
  // Frame k shows simulated time k · speedup / fps.
  const double due = std::floor(time * options_.fps / options_.speedup + 1e-9);
  if (recorder_.frames_written() > due) return;
  overlay_.text = text;
  overlay_.text.time = time;
  last_frame_ = render_picture(config, options_.picture, overlay_);
  while (recorder_.frames_written() <= due) recorder_.write(last_frame_);
}

void ConfigurationVideo::hold(double seconds) {
  if (last_frame_.empty()) throw std::logic_error("ConfigurationVideo::hold: nothing recorded yet");
  const auto frames = static_cast<long>(std::lround(seconds * options_.fps));
  for (long k = 0; k < frames; ++k) recorder_.write(last_frame_);
}

}  // namespace mmc::sim
