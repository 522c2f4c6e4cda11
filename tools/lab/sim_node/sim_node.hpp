#pragma once
// The simulated table as an LCM node (`mmc sim-node --config lab.json`): the stand-in for the
// real table, its cubes and its camera in a sim lab (tools/lab/config/lab_config.hpp).
//
//   in:  MMC_COIL_CMD (coil_cmd_t) set-points through the coils' field model, or
//        MMC_FIELD_CMD (field_cmd_t) directly — as the lab configures (tools/lab/sim_node/table_field.hpp)
//   out: MMC_SIM_TRUTH (sim_truth_t) the true cubes and structures, at truth_rate
//        MMC_CAMERA, or the channel the vision configuration reads: JPEG frames of the
//        lab's camera at its frame rate (tools/lab/sim_node/camera_feed.hpp)
//        MMC_HEARTBEAT as "sim"
//
// The simulator steps at its fixed time step; the wall clock only decides how many steps are
// due: lab time runs time_scale times faster than wall time. When the machine cannot keep up,
// the lab clock slips (announced once in the log) instead of stepping in bursts.
// SIGINT/SIGTERM ends the run; the video (if any) is finished and a summary logged.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>

#include "tools/lab/config/lab_config.hpp"
#include "tools/lab/lcm_bridge/message_auth.hpp"

namespace mmc::sim_node {

struct SimNodeOptions {
  std::optional<std::uint64_t> seed;  // instead of the lab's random start seed
  std::optional<std::filesystem::path> video;  // a video of the true table (sim/render/video.hpp)
  double video_speedup = 8.0;  // lab seconds per second of video
  /// With input field_cmd: apply only authenticated field commands (tools/lab/lcm_bridge/message_auth.hpp).
  std::optional<lcm_bridge::AuthKey> auth_key;
};

/// Runs until stopped; returns the exit code. Throws UserError when LCM cannot be opened or
/// the lab has no simulated table.
int run_sim_node(const lab::LabConfig& lab, const SimNodeOptions& options, std::ostream& log);

/// Writes one camera frame of the lab's start (reference tags and all) to `png`: the frame to
/// fit the lab's camera calibration to with `mmc calibrate-camera`.
void write_reference_frame(const lab::LabConfig& lab, std::optional<std::uint64_t> seed,
                           const std::filesystem::path& png);

}  // namespace mmc::sim_node
