#include "tools/app/mmc/recording.hpp"

#include <fmt/format.h>

#include "sim/motion_executor.hpp"
#include "sim/render/picture.hpp"

namespace mmc::tools {

void add_media_options(cli::ArgParser& p, const std::string& video_help, const std::string& default_speedup) {
  p.add_option("--png", "FINAL.png", "picture of the final configuration");
  p.add_option("--video", "FILE", video_help + " (.mp4 or .avi)");
  // Below 0.01 a second of motion makes minutes of video; above 1000 frames skip whole motions.
  p.add_option("--speedup", "X", "simulated seconds per video second", default_speedup, cli::Range::between(0.01, 1000));
}

MediaRequest media_request(const cli::ArgParser& p) {
  MediaRequest m;
  if (p.has("--png")) m.png = p.get("--png");
  if (p.has("--video")) m.video = p.get("--video");
  m.speedup = p.get_double("--speedup");
  return m;
}

namespace {

sim::VideoOptions video_options(double speedup) {
  sim::VideoOptions options;
  options.speedup = speedup;
  return options;
}

}  // namespace

RunRecorder::RunRecorder(const std::filesystem::path& video, double speedup, const Configuration& start,
                         const sim::SimParams& params, std::string title)
    : name_(video.filename().string()),
      video_(video, start.workspace, video_options(speedup)),
      simulator_(start, params),
      title_(std::move(title)) {}

void RunRecorder::show_progress() {
  // About every second of video at 30 fps: often enough to see it move, rarely enough to cost nothing.
  if (video_.frames_written() - shown_frames_ < 30) return;
  shown_frames_ = video_.frames_written();
  progress_.show(fmt::format("video {}: {} frames, {:.1f} s simulated, motion {}", name_, shown_frames_,
                             simulator_.time(), motions_ + 1));
}

void RunRecorder::play(const std::vector<Motion>& motions, std::vector<int> highlight) {
  video_.set_highlighted_cubes(std::move(highlight));
  for (const Motion& m : motions) {
    const sim::PictureText text{title_, std::nullopt, describe(m), cost_};
    video_.record(simulator_.time(), simulator_.snapshot(), text);
    sim::replay(simulator_, {m}, [&](const sim::Simulator& s) {
      video_.record(s.time(), s.snapshot(), text);
      show_progress();
      return true;
    });
    cost_ += cost(m);
    ++motions_;
  }
  video_.record(simulator_.time(), simulator_.snapshot(), {title_, std::nullopt, "", cost_});
}

void RunRecorder::finish() {
  video_.hold(1.0);
  video_.finish();
}

void write_picture(const std::filesystem::path& png, const Configuration& config, const std::string& title,
                   std::optional<double> cost) {
  sim::PictureOverlay overlay;
  overlay.text = {title, std::nullopt, "", cost};
  sim::write_png(png, sim::render_picture(config, {}, overlay));
}

}  // namespace mmc::tools
