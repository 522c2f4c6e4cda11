#pragma once
// Videos of simulations and plans.
//
// VideoRecorder owns a video being written and takes frames of one size at a fixed frame rate;
// finish() (or the destructor) completes the file. The ffmpeg program encodes it: ".mp4" files
// are H.264 (yuv420p, which every player shows), ".avi" files Motion JPEG.
//
// ConfigurationVideo renders configurations as they come from a simulation, one frame every
// 1/fps of video time, with the cube paths drawn as traces:
//
//   VideoOptions options;
//   options.speedup = 4.0;  // four simulated seconds per second of video
//   ConfigurationVideo video("plan.mp4", start.workspace, options);
//   video.record(0.0, start);
//   ... after every simulator step: video.record(sim.time(), sim.configuration(), {.motion = ...});
//   video.hold(1.0);  // a still of the end

#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

#include "core/configuration.hpp"
#include "sim/render/piped_program.hpp"
#include "sim/render/picture.hpp"

namespace mmc::sim {

class VideoRecorder {
 public:
  /// Opens `path` for frames of `frame_size` at `fps` frames per second. Throws UserError,
  /// naming the file, for an extension other than .mp4 / .avi, an odd frame width or height
  /// for .mp4, a missing folder, or no ffmpeg program; std::invalid_argument for a non-positive
  /// size or frame rate.
  VideoRecorder(const std::filesystem::path& path, cv::Size frame_size, double fps);
  VideoRecorder(const VideoRecorder&) = delete;
  VideoRecorder& operator=(const VideoRecorder&) = delete;

  /// Appends one 8-bit BGR frame of frame_size(); throws std::invalid_argument otherwise.
  void write(const cv::Mat& frame);
  /// Completes the file; throws UserError with ffmpeg's message if it could not be written.
  void finish() { encoder_.finish(); }

  cv::Size frame_size() const { return frame_size_; }
  double fps() const { return fps_; }
  int frames_written() const { return frames_; }

 private:
  std::filesystem::path path_;
  cv::Size frame_size_;
  double fps_;
  int frames_ = 0;
  PipedProgram encoder_;
};

struct VideoOptions {
  double fps = 30.0;            // frames per second of video
  double speedup = 1.0;         // simulated seconds per second of video
  bool traces = true;           // draw each cube's path so far
  double trace_spacing = 0.25;  // keep path points this far apart, in cube radii
  PictureOptions picture;
};

class ConfigurationVideo {
 public:
  /// Opens `path` (see VideoRecorder) for pictures of `workspace`. Throws std::invalid_argument
  /// for a non-positive speedup or trace spacing.
  ConfigurationVideo(const std::filesystem::path& path, const Workspace& workspace,
                     VideoOptions options = {});

  /// Records the workspace at simulated time `time` (s, never decreasing): appends to the
  /// traces and writes every frame that falls due up to `time`, each showing `config`; the
  /// first call writes the first frame. The panel shows `text` with its time set to `time`.
  /// Calls between two frames only extend the traces, so calling after every simulator step
  /// is cheap; calling rarely repeats the picture, so the video keeps the simulated pace.
  void record(double time, const Configuration& config, const PictureText& text = {});
  /// Repeats the last frame for `seconds` of video (a still at the end of a run).
  void hold(double seconds);
  /// Completes the file (see VideoRecorder::finish).
  void finish() { recorder_.finish(); }

  /// Cubes drawn with a halo and a bold trace from now on (for example the two cubes a local
  /// plan connects).
  void set_highlighted_cubes(std::vector<int> cubes) { overlay_.highlighted_cubes = std::move(cubes); }

  int frames_written() const { return recorder_.frames_written(); }
  cv::Size frame_size() const { return recorder_.frame_size(); }

 private:
  VideoOptions options_;
  VideoRecorder recorder_;
  PictureOverlay overlay_;
  cv::Mat last_frame_;
  double last_time_ = 0.0;
};

}  // namespace mmc::sim
