#pragma once
// Where frames come from: a camera (OpenCV VideoCapture), a video file, or a directory of
// images. (Frames arriving over LCM are turned into Frames by the LCM node; this module knows no
// LCM.)
//
// A camera is opened with a buffer of one frame, so each read returns the newest image instead
// of a queue of stale ones: the tracker wants low latency, not every frame.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "vision/frame_source_spec.hpp"

namespace mmc::vision {

struct Frame {
  cv::Mat image;            // grey or BGR, 8 bit
  std::int64_t utime = 0;   // capture time, µs
  std::int64_t seq = 0;     // frame number of its source
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// The next frame, or nothing at the end of a file or directory. Throws mmc::UserError naming
  /// the file or source for a frame that is not an 8-bit image of at most kMaxImageSide a side
  /// (core/image_size.hpp).
  virtual std::optional<Frame> next() = 0;
  /// Names the source in messages and in camera_frame_t.camera.
  virtual std::string name() const = 0;
  /// Seconds between frames when replaying a recording at its own pace; 0 for a live camera,
  /// whose next() waits for the next frame.
  virtual double period_s() const = 0;
};


/// Opens a source; throws mmc::UserError naming the device, file or directory when it cannot.
std::unique_ptr<FrameSource> open_frame_source(const FrameSourceSpec& spec);

}  // namespace mmc::vision
