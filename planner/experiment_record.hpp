#pragma once
// One line of an experiment's results file (JSON Lines): an instance and how planning it went.
//
// Every line stands alone — suite, point, parameters, seeds, strategy, the target and the start
// configuration, and the plan's statistics — so files from shards and reruns concatenate, and
// any instance can be planned again by hand (`mmc plan --target --config`) from its line.
//
//   {"key": "size/n=8/3/seed=1/min-dist", "suite": "size", "point": "n=8", "point_index": 3,
//    "parameters": {"n": 8, "n_red": 4, "workspace_width_rc": 50, "workspace_height_rc": 50,
//                   "shape": null, "colouring": null},
//    "sample": 3, "base_seed": 1, "seed": ..., "config_seed": ..., "perturbation_seed": ...,
//    "allow_contacts": false, "strategy": "min-dist", "timeout_s": 600,
//    "start_structures": 8, "start_in_graph": true, "features": {"n": 8, "red_fraction": 0.5, ...},
//    "success": true, "failure": null, "robust": true, "timeout": false, "planning_time_s": 1.9, "cost": 41.2,
//    "steps": {"rotations": 9, "cycles": 40}, "n_local": 12, "n_config": 9, "n_plan_stack": 7, "tcsa_nodes": 310, "tcsa_edges": 1022,
//    "local_outcomes": {"success": 7, "stuck": 5},
//    "replay": {"exact": true, "assembled": true},
//    "open_loop": [{"perturbation_rc": 0.05, "replays": 10, "assembled": 9}, ...],
//    "target": {...}, "start": {...}}
//
// `features` are the instance's (planner/instance_features.hpp); lines of files written before
// they were recorded get them computed on reading, with the default simulator parameters.
// `steps` (core/motion.hpp count_steps) is optional on reading: older lines lack it.
// `timeout` is true when the plan failed at the time limit (its planning time reached
// timeout_s). `replay` (null for a failed plan) is the plan replayed from its start in one
// world: it must end exactly where the plan says, holding the target (planner/plan_replay.hpp).
// `open_loop` holds the replays from moved starts the run asked for (planner/plan_robustness.hpp). Reading is strict: unknown or missing keys are errors naming the line, and so is
// a key that is not the one its instance fields make.

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/json_io.hpp"
#include "planner/experiment_suites.hpp"
#include "planner/global_planner.hpp"
#include "planner/instance_features.hpp"

namespace mmc::planner {

/// A successful plan replayed from its start, as the coils would play it.
struct PlanTruth {
  bool exact = false;      // every segment ended bit for bit where the plan says
  bool assembled = false;  // the end holds the target
  bool operator==(const PlanTruth&) const = default;
};

/// Open-loop replays from starts moved by at most perturbation_rc.
struct OpenLoopReplays {
  double perturbation_rc = 0.0;
  int replays = 0;
  int assembled = 0;
  bool operator==(const OpenLoopReplays&) const = default;
};

struct ExperimentRecord {
  Instance instance;  // its key() is the line's "key"
  double timeout_s = 0.0;
  int start_structures = 0;
  bool start_in_graph = true;  // the start's structures are a node of the target's TCSA graph
  InstanceFeatures features;

  bool success = false;
  std::string failure;  // empty on success
  bool robust = true;   // every local plan passed the planner's robustness check
  bool timeout = false;
  double planning_time_s = 0.0;
  double planning_cpu_s = 0.0;  // CPU seconds: what a free core would have needed
  double cost = 0.0;
  std::optional<StepCount> steps;  // of the plan's motions; absent in older files
  int n_local = 0;
  int n_config = 0;
  int n_plan_stack = 0;
  int n_plans = 1;  // whole plans the search found (GlobalPlan::n_plans); 1 in older files
  std::size_t tcsa_nodes = 0;
  std::size_t tcsa_edges = 0;
  std::map<std::string, int> local_outcomes;
  std::optional<PlanTruth> replay;        // successful plans only
  std::vector<OpenLoopReplays> open_loop;  // successful plans only, when asked for
  std::string mmc_version;  // of the program that planned it (core/version.hpp); "" in older files

  bool operator==(const ExperimentRecord&) const = default;
};

/// The record of `instance`, whose features are `features`, planned with time limit `timeout_s`
/// into `plan` by this program (mmc_version()); `start_in_graph` says whether its start is a node.
ExperimentRecord make_record(const Instance& instance, double timeout_s, const InstanceFeatures& features,
                             bool start_in_graph, const GlobalPlan& plan);

nlohmann::ordered_json to_json(const ExperimentRecord& record);
ExperimentRecord experiment_record_from_json(const JsonReader& in);

}  // namespace mmc::planner
