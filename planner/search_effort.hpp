#pragma once
// How much the global search spends on a plan shorter than the first it finds: the options it
// weighs before each join, and the local plans it goes on for after the first plan (branch and
// bound; docs/architecture.md, "Branch and bound").

namespace mmc::planner {

/// Planning spent on a shorter plan than the first the search finds.
struct SearchEffort {
  /// Local plans more, after the first plan, spent looking for shorter ones (0: the first plan
  /// stands). Counted as a one-thread search counts them, so the plan does not depend on the
  /// threads; it does where the time limit falls first.
  int improve_local_plans = 0;
  /// Options weighed before each join is taken: the shortest kept local plan of the next this
  /// many options is tried first (1: the strategy's order). Every join costs up to this many
  /// local plans; the first plan found is then the greedy cheapest.
  int cheapest_of = 1;
};

}  // namespace mmc::planner
