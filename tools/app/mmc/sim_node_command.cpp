// mmc sim-node --config lab.json: the simulated table of a sim lab as an LCM node.

#include <iostream>

#include "tools/app/cli/arg_parser.hpp"
#include "tools/lab/config/lab_config.hpp"
#include "tools/app/mmc/commands.hpp"
#include "tools/lab/sim_node/sim_node.hpp"

namespace mmc::tools {

int run_sim_node(const Args& args) {
  cli::ArgParser p("mmc sim-node",
                   "The simulated table of a sim lab: takes coil set-points (MMC_COIL_CMD) or field commands "
                   "(MMC_FIELD_CMD), steps the simulator in lab time, publishes MMC_SIM_TRUTH and JPEG camera "
                   "frames of the lab's camera for the vision node.");
  p.add_required_option("--config", "LAB.json", "lab configuration with a simulated table (see tools/examples/lab/)");
  p.add_option("--seed", "N", "random start seed, instead of the lab's");
  p.add_option("--video", "VIDEO", "record a video of the true table (.mp4 or .avi)");
  p.add_option("--video-speedup", "X", "lab seconds per second of video", "8", cli::Range::positive());
  p.add_option("--auth-key", "KEY", "with input field_cmd, apply only field commands authenticated with this key file");
  p.add_option("--reference-frame", "PNG",
               "write one camera frame of the start (for mmc calibrate-camera) and exit");
  p.set_epilog(
      "Lab time runs time_scale (lab configuration) times faster than wall time; camera frames are\n"
      "stamped with the lab time of the state they show. SIGINT/SIGTERM ends the run.");
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  const lab::LabConfig lab = lab::read_lab_config(p.get("--config"));
  std::optional<std::uint64_t> seed;
  if (p.has("--seed")) {
    const long long s = p.get_int("--seed");
    if (s < 0) throw cli::UsageError("mmc sim-node: --seed expects a seed >= 0");
    seed = static_cast<std::uint64_t>(s);
  }
  if (p.has("--reference-frame")) {
    sim_node::write_reference_frame(lab, seed, p.get("--reference-frame"));
    return cli::kExitOk;
  }
  sim_node::SimNodeOptions options;
  options.seed = seed;
  if (p.has("--video")) options.video = p.get("--video");
  options.video_speedup = p.get_double("--video-speedup");
  if (p.has("--auth-key")) options.auth_key = lcm_bridge::AuthKey::read(p.get("--auth-key"));
  return sim_node::run_sim_node(lab, options, std::cerr);
}

}  // namespace mmc::tools
