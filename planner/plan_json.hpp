#pragma once
// Plan files: what `mmc plan` and `mmc connect` write, and the part of them that replays.
//
// A global plan file (docs/formats.md, "Plan files"):
//   {"success", "failure", "robust", "strategy", "planning_time_s", "planning_cpu_s", "cost", "n_local",
//    "n_config", "n_plan_stack", "tcsa": {"nodes", "edges"}, "local_outcomes",
//    "start", "settle": [motions], "settled", "motions",
//    "local_plans": [{"connection", "outcome", "motions", "cost", "planning_time_s", "final"}],
//    "final", "open_loop": [{"perturbation_rc", "replays", "assembled"}]}
// A local plan file has "success", "failure", "cost", "planning_time_s", "sim_steps",
// "sim_steps_total", "variants", "distance_walked", "slide_in", "toward", "start", "motions",
// "final". Both carry their start, so a plan replays without anything else; configurations
// are written exactly (doubles round-trip), so a replay can be compared bit for bit.

#include <filesystem>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/json_reader.hpp"
#include "planner/connection_options.hpp"
#include "planner/global_planner.hpp"
#include "planner/local_planner.hpp"
#include "planner/plan_replay.hpp"
#include "planner/plan_robustness.hpp"

namespace mmc::planner {

nlohmann::json to_json(const LocalPlan& plan, const Configuration& start);
/// `open_loop`: the plan's open-loop replays from moved starts (planner/plan_robustness.hpp),
/// when measured.
nlohmann::json to_json(const GlobalPlan& plan, const Configuration& start, Strategy strategy,
                       const std::vector<RobustnessCheck>& open_loop = {});

/// What a motions, local plan or global plan file says is to be played.
struct ReplayableFile {
  std::optional<Configuration> start;  // plans carry theirs; a bare motions file does not
  std::vector<PlanSegment> segments;   // one without an expected state for a motions file
  bool is_plan = false;
};

/// Reads any of the three; strict like every reader (unknown keys, bad values: UserError).
ReplayableFile replayable_from_json(const JsonReader& in);
ReplayableFile read_replayable_file(const std::filesystem::path& path);

}  // namespace mmc::planner
