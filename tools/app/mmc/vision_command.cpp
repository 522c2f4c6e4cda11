// mmc vision --config vision.json: the vision LCM node. Frames from the configured source (a
// camera, a video, a directory of images, or camera_frame_t messages on MMC_CAMERA) become tag
// detections on MMC_TAGS and the tracked workspace on MMC_STATE.

#include <iostream>

#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/mmc/commands.hpp"
#include "tools/lab/vision_node/vision_node.hpp"
#include "vision/vision_config.hpp"

namespace mmc::tools {

int run_vision(const Args& args) {
  cli::ArgParser p("mmc vision", "The vision node: AprilTag tracking of the cubes. Reads frames from "
                                 "the configured source and publishes MMC_TAGS and MMC_STATE; the "
                                 "field elevation comes from MMC_FIELD_CMD.");
  p.add_required_option("--config", "vision.json", "node configuration (see tools/examples/vision/)");
  p.add_option("--overlay", "PNG", "write a debug picture of the latest frame here (overrides the config)");
  p.add_option("--max-frames", "N", "stop after N frames");
  p.add_option("--lcm-url", "URL", "LCM provider URL (overrides the config's lcm_url)");
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  vision::VisionConfig config = vision::read_vision_config(p.get("--config"));
  if (p.has("--overlay")) {
    config.overlay = vision::OverlaySpec{p.get("--overlay"), config.overlay ? config.overlay->period_s : 1.0};
  }
  if (p.has("--lcm-url")) config.lcm_url = p.get("--lcm-url");
  const long max_frames = p.has("--max-frames") ? p.get_int("--max-frames") : -1;

  vision_node::run_vision_node(config, max_frames, std::cerr);
  return cli::kExitOk;
}

}  // namespace mmc::tools
