#pragma once
// The daemon's planner and executor: goal → plan from the tracked state → field commands, with
// a check after every walk of the plan, and a new plan whenever the table is not where the
// plan said it would be.
//
//   waiting for cubes ── stable state ──▶ idle (holding the field the cubes show)
//   goal ──▶ settling ── stable state ──▶ planning (plan_global on a worker thread)
//        ──▶ executing a chunk of segment k (its motions expanded into a field trajectory,
//            streamed in lab time) ──▶ checking: the tracked state, once stable, against the
//            model's prediction for that point of the plan:
//              target tracked                  → done (assembled)
//              the segment's structures formed → next segment
//              other structures (a departure)  → global replan, at most max_replans
//              the join still ahead            → the join checked from the tracked state
//                                                (tools/lab/daemon/join_guard.hpp, on a worker
//                                                thread): the rest of the join kept when,
//                                                replayed from there and from perturbed
//                                                copies, it still joins — and the two
//                                                structures are within `drift` of where the
//                                                model had them —, otherwise the join planned
//                                                again from the tracked state (a local replan)
//
// A plan that runs out of time or options is made again from the same state with each other
// strategy in turn before the goal fails: strategies search in other orders, and a hard start
// for one is often easy for another.
//
// Nor is a state the planner cannot start from — structures in no assembly of the target, which
// no field motion parts — the end of the goal: the executor asks for the cubes named by the
// planner to be pulled apart by hand (take_hand_requests, published on MMC_SEPARATE); and when
// every strategy ran out of options where the structures lie (too close to each other or to a
// wall), for them to be moved apart whole, once per successful plan, and when that did not
// help, for the largest structure to be pulled apart (a step back up the graph, which ends at
// the single cubes, from where plans are found as from any scatter). It holds the field and
// plans again once the vision sees the table changed, for at most executor.separation_wait lab
// seconds (0: the goal fails at once).
//
// A plan's segments are its settling wait (if any) and then its steps, one local plan each; a
// chunk of a step ends before each of its rotations (and before a walk once it has run for
// executor.check_every lab seconds), so every chunk is one realignment and the walk after it
// — the literature's "align, walk, realign", closed over the camera like a model-predictive
// controller. Every chunk of a join but a plan's first is streamed only after the check from
// the tracked state. The predictions are the model's own: the motions replayed in one
// simulated world from the state they were checked or planned for. A plan is used only for
// the state it was made for: if the table moved while it was computed, it is made again — at most
// kStaleInARow times in a row (on a starved machine every plan takes longer than the table keeps
// still): the next such plan, if the table still holds its structures, is kept, and its first join
// checked from the tracked state like every later one (a join check that went stale too: its rest
// is streamed). Every tick returns the
// field to command now — also while holding and planning, because the coil driver's watchdog
// ramps the coils down when commands stop. A goal that is a run of motions (the calibration
// routine) skips planning and checking: the motions are streamed as one chunk from the first
// stable state, and the goal is done at the next. Plans in flight are stopped when the goal changes or
// the executor is destroyed. Nothing here knows LCM: the daemon feeds states and goals in and
// publishes what comes out.

#include <cstdint>
#include <future>
#include <optional>
#include <ostream>
#include <stop_token>
#include <string>
#include <vector>

#include <mmc/workspace_state_t.hpp>

#include "core/configuration.hpp"
#include "core/field_trajectory.hpp"
#include "core/polyomino_multiset.hpp"
#include "planner/global_planner.hpp"
#include "planner/local_planner.hpp"
#include "sim/simulator.hpp"
#include "tools/lab/config/lab_clock.hpp"
#include "tools/lab/config/lab_config.hpp"
#include "tools/lab/daemon/goal.hpp"
#include "tools/lab/daemon/join_guard.hpp"
#include "tools/lab/daemon/tracked_state.hpp"

namespace mmc::mmcd {

/// A finished plan, for MMC_PLAN.
struct PlanReport {
  planner::GlobalPlan plan;
  std::int64_t goal_seq = -1;
  std::int64_t state_seq = -1;  // the tracked state it was planned from
};

/// The strategy of planning attempt `attempt` (0, 1, 2) for a goal of strategy `goal`: the
/// goal's first, then the others in enum order — mmcd plans again with them after a plan from
/// the same state fails by its time limit or with every option tried.
planner::Strategy strategy_of_attempt(planner::Strategy goal, int attempt);

/// Plans (and join checks) dropped in a row, since the table moved while they were made, before
/// the next one is used anyway; see PlanExecutor.
inline constexpr int kStaleInARow = 2;

/// A hand asked for on the table (MMC_SEPARATE).
struct HandRequest {
  std::vector<int> cubes;  // ascending
  bool whole = false;      // false: each cube put down alone; true: their structures moved apart, bonds kept
};

/// How the current (or last) goal went.
struct GoalResult {
  std::string goal;           // the target's name
  bool finished = false;
  bool assembled = false;
  bool played = false;        // a run of motions: streamed to the end, the table still after
  std::string failure;        // why not, once finished without assembling or playing
  int plans = 0;              // global plans made
  int replans = 0;            // global plans after departures
  int local_replans = 0;      // joins planned again from the tracked state
  int stale_plans = 0;        // plans dropped because the table moved while they were made
  int separations = 0;        // times cubes were asked to be pulled apart by hand
  double executed_cost = 0.0;  // rad: the motions streamed to the end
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
  /// The coil driver reports a latched fault (`what` describes it): a goal in progress fails at
  /// once with it, since no field reaches the cubes until an operator resets the coils.
  void on_coil_fault(const std::string& what);
  /// A simulated table reports its lab time: the executor's clock follows it from now on.
  void follow_table_clock(double lab_time) { clock_.follow(lab_time); }
  /// The lab time now, which the field of tick() is for.
  double lab_time() const { return clock_.now(); }
  /// Advances the executor; returns the field to command now, or nullopt before the cubes
  /// have been seen (nothing to hold yet).
  std::optional<FieldState> tick();
  /// Plans finished since the last call.
  std::vector<PlanReport> take_plans() { return std::exchange(finished_plans_, {}); }
  /// Hands asked for since the last call (for MMC_SEPARATE).
  std::vector<HandRequest> take_hand_requests() { return std::exchange(hand_requests_, {}); }

  const GoalResult& result() const { return result_; }
  /// One line: what the executor is doing.
  std::string status() const;

 private:
  enum class Phase { kWaitingForCubes, kIdle, kSettling, kPlanning, kCheckingJoin, kExecuting, kAwaitingHand, kDone };
  struct Chunk {
    std::vector<Motion> motions;
    Configuration predicted;  // the model's state after the chunk
  };
  struct Segment {
    std::string label;
    std::optional<planner::LocalRequest> join;  // none for the settling wait
    std::vector<Chunk> chunks;
    PolyominoMultiset before;    // the tracked shapes it starts from
    PolyominoMultiset expected;  // the tracked shapes when it went as planned
  };
  // What the worker threads return: the plan with the model's predictions for it, computed
  // there too, since replaying a plan may take longer than the coil watchdog waits.
  struct PlannedGoal {
    planner::GlobalPlan plan;
    std::vector<Segment> segments;  // empty unless the plan succeeded
  };
  struct CheckedJoin {
    JoinDecision decision;
    std::vector<Chunk> chunks;  // of decision.motions
  };

  void enter(Phase phase);
  void begin_goal();
  void on_stable(const TrackedState& state);
  /// Streams the goal's run of motions from `state`, as one chunk with no check.
  void start_run(const TrackedState& state);
  void check_chunk(const TrackedState& state);
  /// Plans the goal from `state` on a worker thread: with the goal's strategy, or on a retry
  /// after a plan that ran out of time or options, the `attempt`-th of the others (in enum order).
  void start_planning(const TrackedState& state, int attempt = 0);
  void take_plan(PlannedGoal planned);
  /// Checks the rest of the current join (`rest`, empty when it must be planned again) from
  /// `state` on a worker thread; `why` says why the rest was dropped, when it was.
  void start_join_check(const TrackedState& state, std::vector<Motion> rest, const std::string& why);
  void take_join_decision(CheckedJoin checked);
  enum class TableSince { kStill, kMovedDrop, kMovedGoOn };
  /// Whether the table still holds `planned_from` (same structures, no cube moved further
  /// than twice the stable distance); when not, counts and logs a stale plan, and says whether
  /// to drop it or, kStaleInARow stale plans in a row and the structures unchanged, go on.
  TableSince table_since(const Configuration& planned_from);
  /// Checks the first join of a plan kept although the table moved while it was made, from `state`.
  void check_plan_start(const TrackedState& state);
  void start_chunk();
  /// Counts a departure; plans again from `stable`, or from the next stable state.
  void replan(const std::string& why, const TrackedState* stable);
  void finish(bool assembled, const std::string& failure, const PolyominoMultiset& shapes);
  /// The cubes of the largest structure of two or more in `c` (the first of equals), or none.
  std::vector<int> largest_structure(const Configuration& c) const;
  /// Asks for a hand, since the planner failed (`why`).
  void ask_for_hand(HandRequest request, const std::string& why);
  /// `motions` in chunks, with the model's state after each: replayed in `model` from where it is.
  std::vector<Chunk> predicted_chunks(sim::Simulator& model, const std::vector<Motion>& motions) const;
  /// The segments of a successful plan made from `from`, with the model's predictions.
  std::vector<Segment> segments_of(const planner::GlobalPlan& plan, const Configuration& from) const;
  /// Every motion of `segment`, its chunks in order.
  static std::vector<Motion> motions_of(const Segment& segment);
  /// The largest distance (m) between a cube of `a` and the same cube of `b`.
  static double max_displacement(const Configuration& a, const Configuration& b);
  /// How far (m) the cubes of the join's two structures are from where the model has them.
  double drift(const TrackedState& state, const Segment& segment, const Configuration& predicted) const;

  const lab::LabConfig& lab_;
  std::ostream& log_;
  lab::LabClock clock_;
  Phase phase_ = Phase::kWaitingForCubes;
  double phase_wall_ = 0.0;  // when the phase began
  std::optional<FieldState> hold_;  // the field between chunks
  FieldState commanded_;            // the last field tick() returned
  std::optional<Goal> goal_;
  double goal_wall_ = 0.0;
  double goal_lab_ = 0.0;
  StabilityWatch watch_;
  std::optional<TrackedState> latest_;  // the latest complete state
  PolyominoMultiset latest_shapes_;     // of the latest state
  std::future<PlannedGoal> planning_;
  std::future<CheckedJoin> join_check_;
  std::stop_source planning_stop_;  // asks the plan being computed to stop
  std::int64_t planning_from_ = -1;
  std::optional<TrackedState> planning_state_;  // the state the plan in flight is made from
  int planning_attempt_ = 0;                     // its strategy: see start_planning
  Configuration planned_from_;   // the state the plan in flight was made for
  bool planning_stale_ = false;  // the goal changed while planning
  std::vector<Segment> segments_;
  std::size_t segment_ = 0;  // executing, or checked after
  std::size_t chunk_ = 0;    // of the segment
  bool checking_ = false;    // settling after a chunk, not before planning
  bool unstarted_ = false;   // checking before the first chunk of a plan kept though the table moved
  int stale_in_a_row_ = 0;   // plans and join checks dropped since the last chunk began
  int local_replans_here_ = 0;  // of the current segment
  std::optional<Configuration> last_local_start_;  // the tracked state the join was last planned again from
  std::int64_t join_check_from_ = -1;  // the tracked state the join is checked from
  std::string join_check_why_;         // why its rest was dropped before the check, if it was
  FieldTrajectory trajectory_;
  double chunk_lab_ = 0.0;  // lab time the chunk started
  std::vector<PlanReport> finished_plans_;
  std::vector<HandRequest> hand_requests_;
  HandRequest hand_;               // the last one asked for
  Configuration hand_from_;        // the state then
  PolyominoMultiset hand_shapes_;  // its structures
  bool moved_apart_ = false;       // structures were moved apart since the last plan that succeeded
  std::string hand_why_;           // why the planner could not start then
  double hand_lab_ = 0.0;          // lab time of the request
  GoalResult result_;
};

}  // namespace mmc::mmcd
