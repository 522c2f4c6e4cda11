#pragma once
// A goal of the daemon: a target polyomino to assemble from the lab's cubes, with how to plan
// it — or a fixed run of motions to play (the calibration routine, whose recording
// `mmc calibrate-sim` fits). Goals come from `mmcd --goal target.json`, `mmcd --run-motions
// M.json` or as goal_t messages on MMC_GOAL (targets only).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <mmc/goal_t.hpp>

#include "core/cube.hpp"
#include "core/motion.hpp"
#include "core/json_io.hpp"
#include "tools/lab/config/lab_config.hpp"

namespace mmc::mmcd {

struct Goal {
  Target target;  // its name names the goal; its shape is empty for a run of motions
  /// A run: played open loop once the cubes are tracked and still, no plan and no checks; done
  /// when every motion is streamed and the table is still again.
  std::vector<Motion> run;
  std::int64_t seq = -1;  // of its goal_t message; −1 for a goal given on the command line
  lab::PlannerSettings planner;
};

/// The goal of a goal_t message: the lab's planner settings, with the message's strategy and
/// time limit where it gives them (0: the lab's; else 0.1 s to a day). Throws UserError for an
/// unknown strategy, a time limit outside that range, or a target that is not a connected set of
/// distinct cells. Text from the message is made printable (tools/lab/lcm_bridge/printable.hpp).
Goal goal_from_lcm(const goal_t& message, const lab::PlannerSettings& lab_planner);

/// Why the lab's cubes (their types) cannot make `target`, or nullopt: the global planner
/// assembles a target from exactly its cubes.
std::optional<std::string> goal_problem(const Polyomino& target, const std::vector<CubeType>& cubes);

}  // namespace mmc::mmcd
