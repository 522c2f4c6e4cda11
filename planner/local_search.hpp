#pragma once
// The search planner: Align–Walk–Realign after each of a set of opening moves, keeping the
// best plan (docs/architecture.md, "Local planner").
//
// Align–Walk–Realign follows one rule, so where that rule leads into a wrong join or a long
// way round, every one of its variants does. The search first plays an opening move — a walk
// of a few cycles at ± the far walking angle, or a turn by ±45°, ±90°, 180°
// (LocalPlannerOptions) — from the start, each in its own simulator, and completes it with
// Align–Walk–Realign; for north–south joins it also runs Align–Walk–Realign from the start with
// wider sideways offsets, which pass other faces of B at a safer distance. The plan from the
// start itself (the warm start) is one of the candidates, so the search is never worse than
// Align–Walk–Realign. An opening whose length under `objective` (cost, or steps) plus the lower
// bound from where it ends (planner/local_bound.hpp) cannot beat the warm start is not
// completed, and a completion stops once it is longer than the warm start's plan leaves it.
//
// The best success under `objective` wins, ties to the warm start and then to the earlier
// opening; each completion's limit depends on the warm start only, so the plan is the same
// with any number of threads. Each returned plan's motions, played from the start, end in its
// final state: the opening and its completion run in one simulator history.

#include "planner/local_planner.hpp"

namespace mmc::planner {

/// The search from `start`, given Align–Walk–Realign's plan `warm` from it.
LocalPlan search_local(const Configuration& start, const LocalRequest& request, const LocalPlan& warm,
                       const LocalPlannerOptions& options, const sim::SimParams& sim_params,
                       const MultisetFilter& accept, const PlanningLimits& limits);

}  // namespace mmc::planner
