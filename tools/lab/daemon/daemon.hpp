#pragma once
// The lab control daemon `mmcd` (docs/architecture.md, "The lab"): runs the lab's nodes and the closed loop
// camera → vision → tracked state → planner → field commands → coils → table.
//
// It starts, as child processes (tools/lab/daemon/node_supervisor.hpp): the LCM recorder (with a
// record folder), the simulated table (a sim lab), the coil driver (when the lab has coils)
// and the vision node, all on the lab's LCM URL. Then it plans and executes goals
// (tools/lab/daemon/plan_executor.hpp): MMC_STATE and MMC_GOAL in, MMC_FIELD_CMD at the command
// rate and MMC_PLAN out, heartbeats as "mmcd".
//
// It ends on SIGINT/SIGTERM, when a node dies for good, at the time limit, or — when asked —
// once the goal is done: the field commands stop, the nodes are stopped in reverse order (the
// coil driver ramps the coils down on its SIGTERM and waits for the device to confirm), every
// child is reaped, and a summary is printed (and written to <record>/result.json).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>

#include "tools/lab/config/lab_config.hpp"
#include "tools/lab/daemon/goal.hpp"

namespace mmc::mmcd {

struct DaemonOptions {
  std::optional<Goal> goal;
  bool exit_when_done = false;  // stop once the goal is assembled or has failed
  std::optional<double> timeout_s;  // wall clock
  /// The folder for lab.lcm (every message), truth.mp4 (a sim lab's true table), result.json
  /// and logs/<node>.log.
  std::optional<std::filesystem::path> record_dir;
  std::optional<std::uint64_t> seed;  // the simulated table's random start
  std::filesystem::path mmc_binary;   // the `mmc` executable the nodes run
};

/// Runs the lab; returns the exit code: 0 when stopped by a signal with every node stopping
/// cleanly, or when the goal was assembled or its run played (--exit-when-done); 1 when the goal failed, the time
/// limit passed or a node failed. Throws UserError for a goal the lab's cubes cannot make or
/// when LCM or a node cannot be started. The summary goes to `out`, progress to `log`.
int run_daemon(const lab::LabConfig& lab, const DaemonOptions& options, std::ostream& out, std::ostream& log);

}  // namespace mmc::mmcd
