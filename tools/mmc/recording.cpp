#include "tools/mmc/recording.hpp"

#include "sim/motion_executor.hpp"
#include "sim/picture.hpp"

namespace mmc::tools {

RunRecorder::RunRecorder(const std::optional<std::filesystem::path>& video, const Workspace& workspace,
                         double speedup, std::string title)
    : title_(std::move(title)) {
  if (!video) return;
  sim::VideoOptions options;
  options.speedup = speedup;
  video_.emplace(*video, workspace, options);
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
