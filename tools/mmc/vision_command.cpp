// mmc vision --config vision.json: the vision LCM node. Frames from the configured source (a
// camera, a video, a directory of images, or camera_frame_t messages on MMC_CAMERA) become tag
// detections on MMC_TAGS and the tracked workspace on MMC_STATE.

#include <iostream>
#include <optional>
#include <string>

#include <fmt/format.h>
#include <lcm/lcm-cpp.hpp>
#include <mmc/camera_frame_t.hpp>
#include <mmc/field_cmd_t.hpp>
#include <mmc/heartbeat_t.hpp>

#include "core/overloaded.hpp"
#include "tools/cli/arg_parser.hpp"
#include "tools/lcm_bridge/subscription.hpp"
#include "tools/lcm_bridge/vision_convert.hpp"
#include "tools/mmc/commands.hpp"
#include "tools/node/node_bus.hpp"
#include "tools/node/node_loop.hpp"
#include "vision/overlay.hpp"
#include "vision/vision_config.hpp"

namespace mmc::tools {
namespace {

// Turns frames into messages; counts what went wrong instead of dying on one bad frame.
class VisionNode {
 public:
  VisionNode(lcm::LCM& lcm, node::NodeLoop& loop, const vision::VisionConfig& config)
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

int run_vision(const Args& args) {
  cli::ArgParser p("mmc vision", "The vision node: AprilTag tracking of the cubes. Reads frames from "
                                 "the configured source and publishes MMC_TAGS and MMC_STATE; the "
                                 "field elevation comes from MMC_FIELD_CMD.");
  p.add_option("--config", "vision.json", "node configuration (see tools/examples/vision/)");
  p.add_option("--overlay", "PNG", "write a debug picture of the latest frame here (overrides the config)");
  p.add_option("--max-frames", "N", "stop after N frames");
  p.add_option("--lcm-url", "URL", "LCM provider URL (overrides the config's lcm_url)");
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  if (!p.has("--config")) throw cli::UsageError("mmc vision: --config is required");
  vision::VisionConfig config = vision::read_vision_config(p.get("--config"));
  if (p.has("--overlay")) {
    config.overlay = vision::OverlaySpec{p.get("--overlay"), config.overlay ? config.overlay->period_s : 1.0};
  }
  if (p.has("--lcm-url")) config.lcm_url = p.get("--lcm-url");
  const long max_frames = p.has("--max-frames") ? p.get_int("--max-frames") : -1;

  node::NodeBus bus("mmc vision", config.lcm_url);
  lcm::LCM& lcm = bus.lcm();
  node::NodeLoop loop(lcm, bus.stop(), "vision");
  VisionNode vision_node(lcm, loop, config);
  const auto count_frame = [&] {
    if (max_frames >= 0 && vision_node.frames() >= max_frames) loop.request_stop();
  };
  lcm_bridge::Rejections rejections(std::cerr, "vision");
  lcm_bridge::Subscription<field_cmd_t> field(
      lcm, "MMC_FIELD_CMD",
      [&](const field_cmd_t& cmd) { vision_node.set_elevation(lcm_bridge::elevation_from_lcm(cmd.elevation)); },
      &rejections);

  std::optional<lcm_bridge::Subscription<camera_frame_t>> lcm_frames;
  std::unique_ptr<vision::FrameSource> source;
  std::visit(Overloaded{
                 [&](const vision::LcmFrameSpec& spec) {
                   const auto on_frame = [&, channel = spec.channel](const camera_frame_t& msg) {
                     try {
                       vision_node.process(lcm_bridge::image_from_lcm(msg), {msg.utime, msg.seq});
                     } catch (const std::exception& e) {  // a bad frame, not a bad node (cv::Exception too)
                       vision_node.reject(e.what());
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
                     vision_node.process(frame->image, {frame->utime, frame->seq});
                     count_frame();
                   });
                 }},
             config.source);
  loop.run();  // a stop signal, the end of a recording or --max-frames: all normal ends
  vision_node.print_summary(std::cerr);
  return cli::kExitOk;
}

}  // namespace mmc::tools
