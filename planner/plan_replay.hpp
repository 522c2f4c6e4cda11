#pragma once
// Replaying a plan the way the coils play it: its motions exactly, from its start, in one
// simulated world, segment by segment against the states the plan promises.
//
// A plan is a promise: these motions, applied to this start, end in these states. The planner
// keeps it by construction (every local plan is simulated from the snapshot the previous one
// ended in, and a snapshot is the simulator's whole state, sim/simulator.hpp), and a replay
// checks it: every segment must end bit for bit where the plan says, and a successful plan must
// then contain its target.

#include <optional>
#include <string>
#include <vector>

#include "core/configuration.hpp"
#include "core/motion.hpp"
#include "core/polyomino.hpp"
#include "planner/global_planner.hpp"
#include "sim/sim_params.hpp"

namespace mmc::planner {

/// A stretch of a plan: motions, and the state the plan says they end in (none for a bare list
/// of motions).
struct PlanSegment {
  std::string label;  // "settling", "step 2/5 (cube 3:N to cube 7:S)"
  std::vector<Motion> motions;
  std::optional<Configuration> expected;
};

struct SegmentReplay {
  Configuration reached;
  bool exact = true;             // reached == expected, bit for bit (true when none was expected)
  bool shapes_as_expected = true;  // the same multiset of structures as the expected state
};

struct PlanReplay {
  std::vector<SegmentReplay> segments;
  Configuration final_state;
  /// Every segment ended exactly where the plan says.
  bool exact() const;
};

/// The segments of `plan`: its settling wait (when it has one), then one per join.
std::vector<PlanSegment> plan_segments(const GlobalPlan& plan);

/// "step 2/5 (cube 3:N to cube 7:S)" for step `index` (from 0) of `count`.
std::string step_label(const LocalRequest& request, std::size_t index, std::size_t count);

/// Plays the segments one after another from `start` in one simulator (sim::replay: nothing
/// added) and compares each end with what it expected.
PlanReplay replay_segments(const Configuration& start, const std::vector<PlanSegment>& segments,
                           const sim::SimParams& sim_params = {});

}  // namespace mmc::planner
