#pragma once
// What a frame source is, as a configuration names it (vision/frame_source.hpp opens one).
// Apart from the opening, so that reading a lab configuration needs no video I/O.

#include <filesystem>
#include <optional>
#include <string>
#include <variant>

namespace mmc::vision {

struct CameraSourceSpec {
  std::string device;  // "0" (an index) or a device path such as /dev/video0
  /// OpenCV capture backend: "v4l2" (Linux cameras), "gstreamer" (device is a pipeline),
  /// "ffmpeg", or "any" (let OpenCV try each in turn).
  std::string api = "v4l2";
  int width = 0;       // pixels; 0 keeps the camera's default
  int height = 0;
  double fps = 0.0;    // 0 keeps the camera's default
};
struct VideoFileSpec {
  std::filesystem::path path;
};
/// Images in file-name order; frame times are seq / fps.
struct ImageDirectorySpec {
  std::filesystem::path path;
  double fps = 10.0;
};
using FrameSourceSpec = std::variant<CameraSourceSpec, VideoFileSpec, ImageDirectorySpec>;

/// The OpenCV capture API of a backend name, if it is one of CameraSourceSpec::api's.
std::optional<int> capture_api(const std::string& name);

}  // namespace mmc::vision
