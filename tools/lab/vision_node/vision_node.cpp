#include "tools/lab/vision_node/vision_node.hpp"

#include <optional>
#include <string>

#include <fmt/format.h>
#include <lcm/lcm-cpp.hpp>
#include <mmc/camera_frame_t.hpp>
#include <mmc/field_cmd_t.hpp>
#include <mmc/heartbeat_t.hpp>

#include "core/overloaded.hpp"
#include "tools/lab/lcm_bridge/subscription.hpp"
#include "tools/lab/lcm_bridge/vision_convert.hpp"
#include "tools/lab/node/node_bus.hpp"
#include "tools/lab/node/node_loop.hpp"
#include "vision/frame_source.hpp"
#include "vision/overlay.hpp"

namespace mmc::vision_node {
namespace {

// Turns frames into messages; counts what went wrong instead of dying on one bad frame.
class FramePublisher {
 public:
  FramePublisher(lcm::LCM& lcm, node::NodeLoop& loop, const vision::VisionConfig& config)
      : lcm_(lcm), loop_(loop), pipeline_(config.pipeline), overlay_(config.overlay) {}

  void process(const cv::Mat& image, lcm_bridge::Stamp frame) {
    const vision::FrameReport report = pipeline_.process(image, frame.utime);
    const tag_detections_t tags = lcm_bridge::to_lcm(report.detections, {node::now_utime(), tags_seq_.next()},
                                                     frame, pipeline_.config().tags.family, report.detect_ms);
    lcm_.publish("MMC_TAGS", &tags);
    // Stamped with the frame's capture time: the time the tracked poses are for.
    const workspace_state_t state = lcm_bridge::to_lcm(report, elevation_, {frame.utime, state_seq_.next()});
    lcm_.publish("MMC_STATE", &state);
    ++frames_;
    detect_ms_ += report.detect_ms;
    tally_ += report.observations.tally;
    if (overlay_ && (!last_overlay_utime_ ||
                     static_cast<double>(frame.utime) - static_cast<double>(*last_overlay_utime_) >=
                         overlay_->period_s * 1e6)) {
      vision::write_image_file(overlay_->path, vision::draw_overlay(image, report, pipeline_.config()));
      last_overlay_utime_ = frame.utime;
    }
  }

  // A frame that could not be used: reported on the heartbeat and counted (and logged by the
  // caller's Rejections).
  void reject(const std::string& why) {
    ++rejected_;
    loop_.set_status(heartbeat_t::STATUS_WARN, lcm_bridge::printable(why));
  }

  void set_elevation(Elevation e) { elevation_ = e; }
  long frames() const { return frames_; }

  void print_summary(std::ostream& out) const {
    out << fmt::format("mmc vision: {} frames ({} rejected), detection {:.2f} ms mean; tags: cubes {}, "
                       "reference {}, unknown id {}, low margin {}, duplicate {}\n",
                       frames_, rejected_, frames_ > 0 ? detect_ms_ / static_cast<double>(frames_) : 0.0, tally_.cubes,
                       tally_.reference, tally_.unknown_id, tally_.low_margin, tally_.duplicate);
  }

 private:
  lcm::LCM& lcm_;
  node::NodeLoop& loop_;
  vision::VisionPipeline pipeline_;
  std::optional<vision::OverlaySpec> overlay_;
  Elevation elevation_ = Elevation::kNeutral;  // a camera cannot see it: from MMC_FIELD_CMD
  node::Sequence tags_seq_;
  node::Sequence state_seq_;
  long frames_ = 0;
  long rejected_ = 0;
  double detect_ms_ = 0.0;
  vision::DetectionTally tally_;
  std::optional<std::int64_t> last_overlay_utime_;
};

}  // namespace

void run_vision_node(const vision::VisionConfig& config, long max_frames, std::ostream& log) {
  node::NodeBus bus("mmc vision", config.lcm_url);
  lcm::LCM& lcm = bus.lcm();
  node::NodeLoop loop(lcm, bus.stop(), "vision");
  FramePublisher publisher(lcm, loop, config);
  const auto count_frame = [&] {
    if (max_frames >= 0 && publisher.frames() >= max_frames) loop.request_stop();
  };
  lcm_bridge::Rejections rejections(log, "vision");
  lcm_bridge::Subscription<field_cmd_t> field(
      lcm, "MMC_FIELD_CMD",
      [&](const field_cmd_t& cmd) { publisher.set_elevation(lcm_bridge::elevation_from_lcm(cmd.elevation)); },
      &rejections);

  std::optional<lcm_bridge::Subscription<camera_frame_t>> lcm_frames;
  std::unique_ptr<vision::FrameSource> source;
  std::visit(Overloaded{
                 [&](const vision::LcmFrameSpec& spec) {
                   const auto on_frame = [&, channel = spec.channel](const camera_frame_t& msg) {
                     try {
                       publisher.process(lcm_bridge::image_from_lcm(msg), {msg.utime, msg.seq});
                     } catch (const std::exception& e) {  // a bad frame, not a bad node (cv::Exception too)
                       publisher.reject(e.what());
                       rejections.add(channel, e.what());
                     }
                     count_frame();
                   };
                   lcm_frames.emplace(lcm, spec.channel, on_frame, &rejections);
                 },
                 [&](const vision::FrameSourceSpec& spec) {
                   source = vision::open_frame_source(spec);
                   loop.every(source->period_s(), [&] {
                     std::optional<vision::Frame> frame = source->next();
                     if (!frame) {
                       loop.request_stop();
                       return;
                     }
                     publisher.process(frame->image, {frame->utime, frame->seq});
                     count_frame();
                   });
                 }},
             config.source);
  loop.run();  // a stop signal, the end of a recording or --max-frames: all normal ends
  publisher.print_summary(log);
}

}  // namespace mmc::vision_node
