#include "sim/render/video.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "core/error.hpp"

namespace mmc::sim {
namespace {

enum class Container { kMp4, kAvi };

Container container_for(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".mp4") return Container::kMp4;
  if (ext == ".avi") return Container::kAvi;
  throw UserError(path.string() + ": a video file must end in .mp4 (H.264) or .avi (Motion JPEG)");
}

// Checks the request before ffmpeg starts, so that a bad one is an error naming the file.
Container checked_container(const std::filesystem::path& path, cv::Size frame_size, double fps) {
  if (frame_size.width <= 0 || frame_size.height <= 0 || !(fps > 0.0) || !std::isfinite(fps)) {
    throw std::invalid_argument("VideoRecorder: the frame size and frame rate must be positive");
  }
  const Container container = container_for(path);
  if (container == Container::kMp4 && (frame_size.width % 2 != 0 || frame_size.height % 2 != 0)) {
    throw UserError(path.string() + ": H.264 video needs an even frame width and height, not " +
                    std::to_string(frame_size.width) + "x" + std::to_string(frame_size.height) + " px");
  }
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  if (!std::filesystem::is_directory(folder)) {
    throw UserError(path.string() + ": cannot write a video there, the folder " + folder.string() +
                    " does not exist");
  }
  return container;
}

std::vector<std::string> ffmpeg_arguments(const std::filesystem::path& path, cv::Size frame_size, double fps) {
  std::vector<std::string> args = {"-nostdin", "-hide_banner", "-loglevel", "error", "-y",
                                   "-f", "rawvideo", "-pix_fmt", "bgr24",
                                   "-video_size", fmt::format("{}x{}", frame_size.width, frame_size.height),
                                   "-framerate", fmt::format("{}", fps), "-i", "-"};
  const std::vector<std::string> codec =
      checked_container(path, frame_size, fps) == Container::kMp4
          ? std::vector<std::string>{"-c:v", "libx264", "-preset", "veryfast", "-crf", "20", "-pix_fmt", "yuv420p",
                                     "-f", "mp4"}
          : std::vector<std::string>{"-c:v", "mjpeg", "-q:v", "3", "-pix_fmt", "yuvj420p", "-f", "avi"};
  args.insert(args.end(), codec.begin(), codec.end());
  args.push_back(path.string());
  return args;
}

}  // namespace

VideoRecorder::VideoRecorder(const std::filesystem::path& path, cv::Size frame_size, double fps)
    : path_(path),
      frame_size_(frame_size),
      fps_(fps),
      encoder_(kFfmpeg, ffmpeg_arguments(path, frame_size, fps), path.string()) {}

void VideoRecorder::write(const cv::Mat& frame) {
  if (frame.size() != frame_size_ || frame.type() != CV_8UC3) {
    throw std::invalid_argument("VideoRecorder::write: " + path_.string() + " takes 8-bit BGR frames of " +
                                std::to_string(frame_size_.width) + "x" + std::to_string(frame_size_.height) +
                                " px");
  }
  if (frame.isContinuous()) {
    encoder_.write(frame.data, frame.total() * frame.elemSize());
  } else {
    for (int row = 0; row < frame.rows; ++row) encoder_.write(frame.ptr(row), frame.cols * frame.elemSize());
  }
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
