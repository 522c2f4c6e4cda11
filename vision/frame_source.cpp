#include "vision/frame_source.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "core/error.hpp"
#include "core/image_size.hpp"
#include "core/overloaded.hpp"
#include "vision/image_file.hpp"

namespace mmc::vision {
namespace {

std::int64_t wall_utime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

class CaptureSource : public FrameSource {
 public:
  CaptureSource(cv::VideoCapture capture, std::string name, bool live)
      : capture_(std::move(capture)), name_(std::move(name)), live_(live) {}

  std::optional<Frame> next() override {
    Frame frame;
    if (!capture_.read(frame.image) || frame.image.empty()) return std::nullopt;
    if (const auto problem = image_size_problem(frame.image.cols, frame.image.rows)) throw UserError(name_ + ": " + *problem);
    // A live camera stamps frames with the wall clock; a file with its own timeline.
    frame.utime = live_ ? wall_utime()
                        : static_cast<std::int64_t>(std::llround(capture_.get(cv::CAP_PROP_POS_MSEC) * 1000.0));
    frame.seq = seq_++;
    return frame;
  }
  std::string name() const override { return name_; }
  double period_s() const override {
    const double fps = capture_.get(cv::CAP_PROP_FPS);
    return live_ || !(fps > 0.0) ? 0.0 : 1.0 / fps;
  }

 private:
  cv::VideoCapture capture_;
  std::string name_;
  bool live_;
  std::int64_t seq_ = 0;
};

class ImageDirectorySource : public FrameSource {
 public:
  ImageDirectorySource(std::vector<std::filesystem::path> files, std::string name, double fps)
      : files_(std::move(files)), name_(std::move(name)), fps_(fps) {}

  std::optional<Frame> next() override {
    if (seq_ >= files_.size()) return std::nullopt;
    const std::filesystem::path& file = files_[seq_];
    Frame frame;
    frame.image = read_image_file(file, cv::IMREAD_UNCHANGED);
    if (frame.image.depth() != CV_8U || (frame.image.channels() != 1 && frame.image.channels() != 3)) {
      throw UserError(file.string() + ": not an 8-bit grey or colour image");
    }
    frame.seq = static_cast<std::int64_t>(seq_);
    frame.utime = static_cast<std::int64_t>(std::llround(static_cast<double>(seq_) * 1e6 / fps_));
    ++seq_;
    return frame;
  }
  std::string name() const override { return name_; }
  double period_s() const override { return 1.0 / fps_; }

 private:
  std::vector<std::filesystem::path> files_;
  std::string name_;
  double fps_;
  std::size_t seq_ = 0;
};

bool is_image_file(const std::filesystem::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".pgm" || ext == ".bmp" ||
         ext == ".tif" || ext == ".tiff";
}

std::unique_ptr<FrameSource> open_camera(const CameraSourceSpec& spec) {
  const std::optional<int> api = capture_api(spec.api);
  if (!api) throw UserError("camera \"" + spec.device + "\": unknown capture api \"" + spec.api + "\"");
  cv::VideoCapture capture;
  const bool index = !spec.device.empty() &&
                     std::all_of(spec.device.begin(), spec.device.end(), [](unsigned char c) { return std::isdigit(c); });
  const bool opened = index ? capture.open(std::stoi(spec.device), *api) : capture.open(spec.device, *api);
  if (!opened) throw UserError("camera \"" + spec.device + "\": cannot open it (api " + spec.api + ")");
  capture.set(cv::CAP_PROP_BUFFERSIZE, 1);
  if (spec.width > 0) capture.set(cv::CAP_PROP_FRAME_WIDTH, spec.width);
  if (spec.height > 0) capture.set(cv::CAP_PROP_FRAME_HEIGHT, spec.height);
  if (spec.fps > 0.0) capture.set(cv::CAP_PROP_FPS, spec.fps);
  return std::make_unique<CaptureSource>(std::move(capture), "camera " + spec.device, true);
}

std::unique_ptr<FrameSource> open_video(const VideoFileSpec& spec) {
  if (!std::filesystem::is_regular_file(spec.path)) {
    throw UserError(spec.path.string() + ": no such video file");
  }
  // FFmpeg reads every common container; trying the other backends on a bad file only adds noise.
  cv::VideoCapture capture(spec.path.string(), cv::CAP_FFMPEG);
  if (!capture.isOpened()) throw UserError(spec.path.string() + ": cannot read it as a video");
  return std::make_unique<CaptureSource>(std::move(capture), spec.path.string(), false);
}

std::unique_ptr<FrameSource> open_directory(const ImageDirectorySpec& spec) {
  if (!std::filesystem::is_directory(spec.path)) {
    throw UserError(spec.path.string() + ": no such directory of images");
  }
  if (!(spec.fps > 0.0)) throw UserError(spec.path.string() + ": the frame rate must be positive");
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(spec.path)) {
    if (entry.is_regular_file() && is_image_file(entry.path())) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) throw UserError(spec.path.string() + ": no images in this directory");
  return std::make_unique<ImageDirectorySource>(std::move(files), spec.path.string(), spec.fps);
}

}  // namespace

std::unique_ptr<FrameSource> open_frame_source(const FrameSourceSpec& spec) {
  return std::visit(Overloaded{[](const CameraSourceSpec& s) { return open_camera(s); },
                               [](const VideoFileSpec& s) { return open_video(s); },
                               [](const ImageDirectorySpec& s) { return open_directory(s); }},
                    spec);
}

}  // namespace mmc::vision
