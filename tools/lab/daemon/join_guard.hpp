#pragma once
// Before each walk of a join the executor asks, from the state the vision tracks: will the rest
// of this join still make it, also if the table is a little off? The model answers — the rest
// of the join replayed from the tracked state and from perturbed copies of it
// (planner::survives_perturbation) — and when it says no, the join is planned again from that
// state before anything moves. Plans made for a state that is no longer the table's are
// never streamed; a join that would, from here, join the wrong faces is planned again while the
// structures are still apart, not found out afterwards.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/configuration.hpp"
#include "core/motion.hpp"
#include "core/polyomino_multiset.hpp"
#include "planner/local_planner.hpp"
#include "planner/plan_robustness.hpp"
#include "sim/sim_params.hpp"

namespace mmc::mmcd {

/// One join of a plan, as the executor runs it.
struct JoinTask {
  planner::LocalRequest request;
  PolyominoMultiset before;  // the structures while it joins...
  PolyominoMultiset after;   // ...and once it has joined: nothing else is acceptable
};

/// What to stream next for a join.
struct JoinDecision {
  std::vector<Motion> motions;     // the rest of the join, from the tracked state
  bool replanned = false;          // planned again: the rest kept would not have joined
  bool robust = false;             // survives perturbation from the tracked state
  std::optional<planner::LocalPlan> failed;  // the join cannot be planned again from here
  std::string why;                 // why the rest was not kept (empty when it was)
};

struct JoinGuardOptions {
  planner::LocalPlannerOptions local;
  planner::RobustnessOptions robustness;
  std::uint64_t seed = 0;  // of the perturbed copies
};

/// Keeps `rest` (the join's remaining motions) when, from `tracked`, it ends in `task.after`
/// and survives perturbation. Otherwise plans the join again from `tracked` with every slide-in
/// direction in turn — the local planner's choice first — and takes the first plan that
/// survives perturbation, or the local planner's choice when none does. `rest` may be empty
/// (a join that must be planned again in any case).
JoinDecision decide_join(const Configuration& tracked, const std::vector<Motion>& rest, const JoinTask& task,
                         const JoinGuardOptions& options, const sim::SimParams& sim_params,
                         const planner::PlanningLimits& limits);

}  // namespace mmc::mmcd
