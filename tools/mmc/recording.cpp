#include "tools/mmc/recording.hpp"

#include "sim/motion_executor.hpp"
#include "sim/picture.hpp"

namespace mmc::tools {

void add_media_options(cli::ArgParser& p, const std::string& video_help, const std::string& default_speedup) {
  p.add_option("--png", "FINAL.png", "picture of the final configuration");
  p.add_option("--video", "FILE", video_help + " (.mp4 or .avi)");
  p.add_option("--speedup", "X", "simulated seconds per video second", default_speedup);
}

MediaRequest media_request(const cli::ArgParser& p) {
  MediaRequest m;
  if (p.has("--png")) m.png = p.get("--png");
  if (p.has("--video")) m.video = p.get("--video");
  m.speedup = p.get_double("--speedup");
  if (!(m.speedup > 0.0)) throw cli::UsageError("--speedup must be positive, got " + p.get("--speedup"));
  return m;
}

RunRecorder::RunRecorder(const MediaRequest& media, const Workspace& workspace, std::string title)
    : title_(std::move(title)) {
  if (!media.video) return;
  sim::VideoOptions options;
  options.speedup = media.speedup;
  video_.emplace(*media.video, workspace, options);
}

Configuration RunRecorder::replay(const Configuration& start, const std::vector<Motion>& motions,
                                  const sim::SimParams& params, std::vector<int> highlight) {
  sim::Simulator simulator(start, params);
  if (!video_) {
    sim::execute(simulator, motions);
    return simulator.snapshot();
  }
  video_->set_highlighted_cubes(std::move(highlight));
  const double offset = time_;
  for (const Motion& m : motions) {
    const sim::PictureText text{title_, std::nullopt, describe(m), cost_};
    video_->record(offset + simulator.time(), simulator.snapshot(), text);
    sim::execute(simulator, {m}, [&](const sim::Simulator& s) {
      video_->record(offset + s.time(), s.snapshot(), text);
      return true;
    });
    cost_ += cost(m);
  }
  time_ = offset + simulator.time();
  video_->record(time_, simulator.snapshot(), {title_, std::nullopt, "", cost_});
  return simulator.snapshot();
}

void RunRecorder::finish() {
  if (video_) video_->hold(1.0);
}

void write_picture(const std::filesystem::path& png, const Configuration& config, const std::string& title,
                   std::optional<double> cost) {
  sim::PictureOverlay overlay;
  overlay.text = {title, std::nullopt, "", cost};
  sim::write_png(png, sim::render_picture(config, {}, overlay));
}

}  // namespace mmc::tools
