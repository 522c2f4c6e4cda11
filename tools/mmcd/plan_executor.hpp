#pragma once
// The daemon's planner and executor: goal → plan from the tracked state → field commands, with
// a check after every step of the plan and a replan when the world has departed from it.
//
//   waiting for cubes ── stable state ──▶ idle (holding the field the cubes show)
//   goal ──▶ settling ── stable state ──▶ planning (plan_global on a worker thread)
//        ──▶ executing segment k (its motions expanded into a field trajectory, streamed in
//            lab time) ──▶ settling: the tracked structures (a multiset of shapes) must be
//            those the plan expected after segment k:
//              target tracked          → done (assembled)
//              as expected             → execute segment k + 1
//              otherwise (a departure) → replan from the tracked state, at most max_replans
//
// A plan's segments are its settling wait (if any) and then its steps, one local plan each.
// Every tick returns the field to command now — also while holding and planning, because the
// coil driver's watchdog ramps the coils down when commands stop. Nothing here knows LCM: the
// daemon feeds states and goals in and publishes what comes out.

#include <cstdint>
#include <future>
#include <optional>
#include <stop_token>
#include <ostream>
#include <string>
#include <vector>

#include <mmc/workspace_state_t.hpp>

#include "core/configuration.hpp"
#include "core/field_trajectory.hpp"
#include "core/polyomino_multiset.hpp"
#include "planner/global_planner.hpp"
#include "tools/lab/lab_clock.hpp"
#include "tools/lab/lab_config.hpp"
#include "tools/mmcd/goal.hpp"
#include "tools/mmcd/tracked_state.hpp"

namespace mmc::mmcd {

/// A finished plan, for MMC_PLAN.
struct PlanReport {
  planner::GlobalPlan plan;
  std::int64_t goal_seq = -1;
  std::int64_t state_seq = -1;  // the tracked state it was planned from
};

/// How the current (or last) goal went.
struct GoalResult {
  std::string goal;           // the target's name
  bool finished = false;
  bool assembled = false;
  std::string failure;        // why not, once finished without assembling
  int plans = 0;
  int replans = 0;            // plans after departures
  double executed_cost = 0.0;  // rad: the segments streamed to the end
  double wall_time_s = 0.0;   // from the goal to its end
  double lab_time_s = 0.0;
  PolyominoMultiset final_shapes;  // tracked at the end
};

class PlanExecutor {
 public:
  PlanExecutor(const lab::LabConfig& lab, std::ostream& log);
  /// Stops a plan still being computed and waits for it (within one simulated motion).
  ~PlanExecutor();
  PlanExecutor(const PlanExecutor&) = delete;
  PlanExecutor& operator=(const PlanExecutor&) = delete;

  /// A new goal replaces the current one (a plan being computed for the old one is stopped).
  void set_goal(Goal goal);
  /// The next MMC_STATE message.
  void on_state(const workspace_state_t& message);
  /// Advances the executor; returns the field to command now, or nullopt before the cubes
  /// have been seen (nothing to hold yet).
  std::optional<FieldState> tick();
  /// Plans finished since the last call.
  std::vector<PlanReport> take_plans() { return std::exchange(finished_plans_, {}); }

  const GoalResult& result() const { return result_; }
  /// One line: what the executor is doing.
  std::string status() const;

 private:
  enum class Phase { kWaitingForCubes, kIdle, kSettling, kPlanning, kExecuting, kDone };
  struct Segment {
    std::string label;
    std::vector<Motion> motions;
    PolyominoMultiset expected;  // the tracked shapes when it went as planned
    double cost = 0.0;
  };

  void enter(Phase phase);
  void begin_goal();
  void on_stable(const TrackedState& state);
  void start_planning(const TrackedState& state);
  void take_plan(planner::GlobalPlan plan);
  void start_segment(std::size_t k);
  /// Counts a departure; plans again from `stable`, or from the next stable state.
  void replan(const std::string& why, const TrackedState* stable);
  void finish(bool assembled, const std::string& failure, const PolyominoMultiset& shapes);

  const lab::LabConfig& lab_;
  std::ostream& log_;
  lab::LabClock clock_;
  Phase phase_ = Phase::kWaitingForCubes;
  double phase_wall_ = 0.0;  // when the phase began
  std::optional<FieldState> hold_;  // the field between segments
  FieldState commanded_;            // the last field tick() returned
  std::optional<Goal> goal_;
  double goal_wall_ = 0.0;
  double goal_lab_ = 0.0;
  StabilityWatch watch_;
  PolyominoMultiset latest_shapes_;  // of the latest state
  std::future<planner::GlobalPlan> planning_;
  std::stop_source planning_stop_;  // asks the plan being computed to stop
  std::int64_t planning_from_ = -1;
  bool planning_stale_ = false;  // the goal changed while planning
  std::vector<Segment> segments_;
  std::size_t segment_ = 0;  // executing, or checked after
  bool checking_ = false;    // settling after a segment, not before planning
  FieldTrajectory trajectory_;
  double segment_lab_ = 0.0;  // lab time the segment started
  std::vector<PlanReport> finished_plans_;
  GoalResult result_;
};

}  // namespace mmc::mmcd
