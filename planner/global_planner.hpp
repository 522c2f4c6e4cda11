#pragma once
// The global planner: assemble a target polyomino from whatever the workspace holds
// (docs/architecture.md, "Global planner").
//
// Depth-first search over physical configurations, guided by the target's two-cut
// sub-assembly graph: at each configuration the connection options are tried in strategy
// order with the local planner, which stops as soon as the workspace leaves the graph. A
// local plan is kept when it succeeded, or when it failed cleanly but moved the workspace to
// another node of the graph; the search goes on from its end state. A configuration whose
// options are all used is popped. Success when the target is in the workspace; failure when
// nothing is left to try, or at the time limit.
//
// Branch and bound: the first plan need not be the shortest (on the size suite, the plans
// different branches give differ up to twofold in cost). With `improve_local_plans`, the
// search goes on past the first plan for that many more local plans, keeping the shortest
// under the local objective, and cuts every branch already as long as the best: each join left
// costs more than nothing. At the time limit or with nothing left, the best plan found stands.
//
// With the search as local planner (LocalPlannerKind::kSearch), the search starts from
// Align–Walk–Realign's whole plan, as each local search starts from its local plan: it plans
// with Align–Walk–Realign first (at the cost objective, its fastest and surest), in at most half
// the time, then with the search in the time left, and keeps the search's plan only when it is
// better (a success, robust, shorter under the local objective); a robust warm plan is also the
// bound of the search's branch and bound from the start. A cheaper join can leave the
// later joins a costlier way, so only whole plans compare; where the search runs out of time,
// Align–Walk–Realign's plan stands. The times and counts are of both.
//
// The contract of a plan: its `motions`, played from `start` in one simulated world exactly as
// the coils play them (sim::replay, nothing added), end bit for bit in `final_state`, and every
// segment — the settling wait, then each step — ends in the state the plan gives for it
// (`settled_state`, each step's `plan.final_state`). It holds by construction: each local plan
// is simulated from the snapshot the previous one ended in, and a snapshot is the simulator's
// whole state (sim/simulator.hpp). planner/plan_replay.hpp checks it.
//
// Deterministic: the search is sequential and every local plan is deterministic, so the same
// inputs give the same plan (up to where a time limit falls), whatever the number of threads.

#include <functional>
#include <map>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "core/configuration.hpp"
#include "core/motion.hpp"
#include "core/polyomino.hpp"
#include "planner/connection_options.hpp"
#include "planner/local_planner.hpp"
#include "planner/plan_robustness.hpp"
#include "planner/search_effort.hpp"
#include "sim/sim_params.hpp"

namespace mmc::planner {

/// What the search did with one local plan, for progress displays and traces.
struct SearchEvent {
  std::size_t depth = 0;      // local plans on the stack below this one
  std::size_t option = 0;     // index among the options of its configuration
  std::size_t options = 0;    // how many that configuration has
  const ConnectionOption* connection = nullptr;
  const LocalPlan* plan = nullptr;
  bool kept = false;          // pushed on the stack
};

struct GlobalPlannerOptions {
  Strategy strategy = Strategy::kMinDist;
  double timeout_s = 600.0;  // wall clock, building the target's TCSA graph included
  /// Hold the field this long (s) before planning, so that cubes already within magnet reach
  /// of each other join first: every option would otherwise share those joins, and when they
  /// leave the assembly graph, every option would fail the same way.
  double settle_s = 3.0;
  /// A configuration other than the start is abandoned after this many local plans in a row
  /// that left the assembly graph (0: never). Every structure moves with the field, so when
  /// two structures are bound to collide wrongly, every option ends the same way; backtracking
  /// costs less than trying them all. A heuristic beyond the reference planner: on 20 random
  /// 12-cube instances it cut the mean planning CPU from 5.2 s to 4.6 s, all still solved.
  int dead_end_rejections = 8;
  SearchEffort effort;
  LocalPlannerOptions local;
  /// A local plan is kept only when it survives perturbation (planner/plan_robustness.hpp);
  /// otherwise it counts as "fragile" and the next option is tried. Robustness is a
  /// preference, not a condition: when no plan of robust local plans exists, the search runs
  /// again without the check in the time left (GlobalPlan::robust false).
  RobustnessOptions robustness;
  /// Options planned at once on threads; the plan does not depend on it. With more than one,
  /// each local plan runs its variants one after another.
  int jobs = 2;
  /// Asks a running plan to stop: it returns within one simulated motion (or kTcsaCheckWork
  /// joins and edges while the graph is built), failing with "cancelled" (a goal change or SIGTERM
  /// in mmcd).
  std::stop_token stop;
  /// Called after every local plan (on the planning thread).
  std::function<void(const SearchEvent&)> on_local_plan;
};

/// One kept local plan of the final plan.
struct PlanStep {
  ConnectionOption option;
  LocalPlan plan;
};

struct GlobalPlan {
  bool success = false;
  std::string failure;          // empty on success
  bool timed_out = false;       // failed at the time limit...
  bool exhausted = false;       // ...or with no option left: another strategy may still succeed
  bool robust = true;           // every local plan passed the robustness check (when there was one)
  double planning_time_s = 0.0;  // wall clock
  double planning_cpu_s = 0.0;   // CPU over every thread that worked on the plan
  double cost = 0.0;
  int n_local = 0;              // local plans simulated, as a one-thread search would
  int n_local_ahead = 0;        // more planned ahead on other threads and never needed
  int n_config = 0;             // configurations explored
  int n_plans = 0;              // whole plans found (the shortest is kept)
  int n_pruned = 0;             // kept local plans cut by the bound: as long as the plan to beat
  std::vector<Motion> settle;   // the wait before the first join (empty when not needed)
  Configuration settled_state;  // where the first join starts: the start after `settle`
  std::vector<PlanStep> steps;  // the plan stack, first join first
  std::vector<Motion> motions;  // everything in order: the settling wait, then each step's motions
  Configuration final_state;
  bool start_in_graph = true;  // false: the start is no node of the graph (true when never built)
  std::size_t tcsa_nodes = 0;  // of the target's graph; how far its build got when time ran out
  std::size_t tcsa_edges = 0;
  std::map<std::string, int> local_outcomes;  // how the local plans tried ended, by reason
  /// When the start (or the settled start) is no node of the graph: the cubes a hand must pull
  /// apart, since no field motion parts bonded cubes — every cube of each structure whose shape
  /// is in no node, or, when each shape is in some node but not together, of the largest
  /// structure (repeated, this ends at the single cubes, a node). Ascending; else empty.
  std::vector<int> to_separate;
};

GlobalPlan plan_global(const Configuration& start, const Polyomino& target, const GlobalPlannerOptions& options = {},
                       const sim::SimParams& sim_params = {});

}  // namespace mmc::planner
