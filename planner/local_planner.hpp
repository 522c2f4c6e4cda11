#pragma once
// The local planner: join a chosen face of one structure to a chosen face of another
// ("Align–Walk–Realign", docs/architecture.md, "Planning").
//
// Grid checks come first and fail without simulating (planner/join_checks.hpp). Then each
// variant — walking toward or away from B (walls stop one structure and let the other catch
// up) × each admissible slide-in direction — runs in its own simulator from the same
// snapshot: align by rotating the field, walk part of the estimated way, realign, repeat;
// near the aim walk small and wait for the magnets; give up when stuck or over the movement
// budget. The best success wins (the cheapest, or with the steps objective the shortest);
// without one, the most useful failure. Under the cost objective a variant stops as soon as it
// costs more than a success already found: it could not have won. The choice never depends on
// which variant finished first, so the plan is the same with or without threads. The search
// planner (planner/local_search.hpp) builds on this one.

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <stop_token>
#include <string>
#include <vector>

#include "core/configuration.hpp"
#include "core/motion.hpp"
#include "core/polyomino_multiset.hpp"
#include "planner/join_checks.hpp"
#include "planner/local_planner_options.hpp"
#include "sim/sim_params.hpp"

namespace mmc::planner {

/// Join face `face_a` of cube `cube_a` to face `face_b` of cube `cube_b` (configuration indices).
struct LocalRequest {
  int cube_a = 0;
  Face face_a = Face::kEast;
  int cube_b = 1;
  Face face_b = Face::kWest;
  /// Only try this slide-in direction (all admissible ones otherwise).
  std::optional<SlideIn> slide_in = std::nullopt;
};

/// Outcomes, from the most to the least useful to a caller choosing what to try next.
enum class LocalOutcome {
  kSuccess,
  kImpossible,          // a grid check failed (see join_failure), before or during the plan
  kBadRequest,          // cube indices out of range, or both cubes in one structure already
  kInvalidPolyomino,    // an invalid polyomino formed in the workspace
  kRejected,            // the caller's filter rejected the workspace's structures
  kConnectedElsewhere,  // A and B joined, but at other faces
  kStuck,               // no progress, even after a straight align and a wait
  kBudget,              // movement budget spent
  kTimeout,             // the caller's deadline passed
  kCancelled,           // the caller asked to stop
  kOutbid,              // a variant stopped once it cost more than another's success or the caller's limit
};

struct LocalStats {
  std::int64_t sim_steps = 0;        // of the returned variant
  std::int64_t sim_steps_total = 0;  // over all variants (fewer when cheap successes cut others short)
  double wall_time_s = 0.0;
  double helper_cpu_s = 0.0;   // CPU of variants run on threads other than the caller's
  std::size_t motions = 0;     // of the returned plan
  double distance_walked = 0.0;  // m, path of cube A in the returned plan
  int variants = 0;
  int openings = 0;            // opening moves the search completed (0 for Align–Walk–Realign)
};

struct LocalPlan {
  LocalOutcome outcome = LocalOutcome::kBadRequest;
  JoinFailure join_failure = JoinFailure::kNone;  // with kImpossible
  std::vector<Motion> motions;  // as executed, settling waits included
  double cost = 0.0;
  Configuration final_state;    // where the returned variant ended (the start when none ran)
  LocalStats stats;
  SlideIn slide_in = SlideIn::kStraight;
  bool toward = true;           // walked toward B (false: away, using a wall)

  bool success() const { return outcome == LocalOutcome::kSuccess; }
  /// One line for reports: "success", "impossible: face in a cave", "stuck", ...
  std::string failure_reason() const;
};

/// Lets the caller stop a plan as soon as the workspace holds something it cannot use (the
/// global planner passes "is still a node of the assembly graph").
using MultisetFilter = std::function<bool(const PolyominoMultiset&)>;

/// When to give up: at a deadline (kTimeout), or when the caller asks (kCancelled). Checked after
/// every motion a variant simulates, so a plan ends within one motion of either.
struct PlanningLimits {
  std::optional<std::chrono::steady_clock::time_point> deadline;
  std::stop_token stop;
};

/// Plans the join with the planner `options.planner` names.
LocalPlan plan_local(const Configuration& start, const LocalRequest& request,
                     const LocalPlannerOptions& options = {}, const sim::SimParams& sim_params = {},
                     const MultisetFilter& accept = {}, const PlanningLimits& limits = {});

/// Align–Walk–Realign alone, whatever `options.planner` says. Variants stop (kOutbid) once
/// their length under `options.objective` is above `limit`; the result is kOutbid when every
/// variant did.
LocalPlan plan_align_walk_realign(const Configuration& start, const LocalRequest& request,
                                  const LocalPlannerOptions& options, const sim::SimParams& sim_params,
                                  const MultisetFilter& accept, const PlanningLimits& limits, double limit);

/// The length of `motions` that `objective` minimises: their cost (rad) or their steps.
double plan_length(const std::vector<Motion>& motions, LocalObjective objective);

/// Whether success `a` is a better plan than success `b` under `objective` (ties: not better).
bool better_plan(const LocalPlan& a, const LocalPlan& b, LocalObjective objective);

std::string_view to_string(LocalOutcome outcome);

}  // namespace mmc::planner
