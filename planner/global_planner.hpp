#pragma once
// The global planner: assemble a target polyomino from whatever the workspace holds
// (ARCHITECTURE §6, global planner).
//
// Depth-first search over physical configurations, guided by the target's two-cut
// sub-assembly graph: at each configuration the connection options are tried in strategy
// order with the local planner, which stops as soon as the workspace leaves the graph. A
// local plan is kept when it succeeded, or when it failed cleanly but moved the workspace to
// another node of the graph; the search goes on from its end state. A configuration whose
// options are all used is popped. Success when the target is in the workspace; failure when
// nothing is left to try, or at the time limit.
//
// Deterministic: the search is sequential and every local plan is deterministic, so the same
// inputs give the same plan (up to where a time limit falls).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/configuration.hpp"
#include "core/motion.hpp"
#include "core/polyomino.hpp"
#include "planner/connection_options.hpp"
#include "planner/local_planner.hpp"
#include "sim/sim_params.hpp"

namespace mmc::planner {

struct GlobalPlannerOptions {
  Strategy strategy = Strategy::kMinDist;
  double timeout_s = 600.0;  // wall clock
  LocalPlannerOptions local;
};

/// One kept local plan of the final plan.
struct PlanStep {
  ConnectionOption option;
  LocalPlan plan;
};

struct GlobalPlan {
  bool success = false;
  std::string failure;          // empty on success
  double planning_time_s = 0.0;
  double cost = 0.0;
  int n_local = 0;              // local plans simulated
  int n_config = 0;             // configurations explored
  std::vector<PlanStep> steps;  // the plan stack, first join first
  std::vector<Motion> motions;  // all steps' motions in order
  Configuration final_state;
  std::size_t tcsa_nodes = 0;
  std::size_t tcsa_edges = 0;
  std::map<std::string, int> local_outcomes;  // how the local plans tried ended, by reason
};

GlobalPlan plan_global(const Configuration& start, const Polyomino& target, const GlobalPlannerOptions& options = {},
                       const sim::SimParams& sim_params = {});

}  // namespace mmc::planner
