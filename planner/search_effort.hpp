#pragma once
// How much the global search spends on a plan shorter than the first it finds: the local plans
// it goes on for after the first plan (branch and bound; docs/architecture.md, "Global
// planner"). Its own type, so that the CLI, the lab configuration and the experiments pass it whole.

namespace mmc::planner {

/// Planning spent on a shorter plan than the first the search finds.
struct SearchEffort {
  /// Local plans more, after the first plan, spent looking for shorter ones (0: the first plan
  /// stands). Counted as a one-thread search counts them, so the plan does not depend on the
  /// threads; it does where the time limit falls first.
  int improve_local_plans = 0;
};

}  // namespace mmc::planner
