#include "tools/lab/daemon/plan_executor.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include <sys/resource.h>
#include <unistd.h>

#include <fmt/format.h>

#include "core/structures.hpp"
#include "planner/plan_replay.hpp"
#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"

namespace mmc::mmcd {
namespace {

// Planning runs beside the nodes that keep the table fed — the coil driver, the simulated
// table, this daemon's own tick —, which must not wait for it: a worker thread (and the threads
// it starts, which inherit it) gives way to them. On Linux the nice value is per thread.
void give_way() { setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), 10); }

constexpr int kStrategies = 3;

std::string cube_list(const std::vector<int>& cubes) {
  std::string list;
  for (const int c : cubes) list += (list.empty() ? "" : " ") + std::to_string(c);
  return list;
}

// A segment's motions cut before every rotation, and before a walk once the chunk has run for
// `check_every` lab seconds: each chunk is one realignment and (part of) the walk after it.
std::vector<std::vector<Motion>> chunks_of(const std::vector<Motion>& motions, const TrajectoryOptions& options,
                                           double check_every) {
  std::vector<std::vector<Motion>> chunks;
  double lasted = 0.0;
  for (const Motion& m : motions) {
    const bool cut = std::holds_alternative<Rotate>(m) || (std::holds_alternative<PivotWalk>(m) && lasted >= check_every);
    if (chunks.empty() || (cut && !chunks.back().empty())) {
      chunks.emplace_back();
      lasted = 0.0;
    }
    chunks.back().push_back(m);
    lasted += expand({m}, {}, options).duration();
  }
  return chunks;
}

}  // namespace

planner::Strategy strategy_of_attempt(planner::Strategy goal, int attempt) {
  if (attempt == 0) return goal;
  int k = 0;
  for (const planner::Strategy s : {planner::Strategy::kMinDist, planner::Strategy::kGrowLargest, planner::Strategy::kGrowSmallest}) {
    if (s != goal && ++k == attempt) return s;
  }
  return goal;
}

std::vector<PlanExecutor::Chunk> PlanExecutor::predicted_chunks(sim::Simulator& model, const std::vector<Motion>& motions) const {
  std::vector<Chunk> chunks;
  for (std::vector<Motion>& part : chunks_of(motions, model.params().trajectory_options(), lab_.executor.check_every)) {
    sim::replay(model, part);
    chunks.push_back({std::move(part), model.snapshot()});
  }
  return chunks;
}

PlanExecutor::PlanExecutor(const lab::LabConfig& lab, std::ostream& log)
    : lab_(lab),
      log_(log),
      clock_(lab.time_scale),
      phase_wall_(lab::LabClock::wall_seconds()),
      watch_(lab.cube_types().size(), lab.executor.stable_states, lab.executor.stable_distance * lab.cube_radius()) {}

PlanExecutor::~PlanExecutor() {
  planning_stop_.request_stop();
  if (planning_.valid()) planning_.wait();
  if (join_check_.valid()) join_check_.wait();
}

void PlanExecutor::enter(Phase phase) {
  phase_ = phase;
  phase_wall_ = lab::LabClock::wall_seconds();
  if (phase == Phase::kSettling || phase == Phase::kWaitingForCubes || phase == Phase::kAwaitingHand) watch_.restart();
}

void PlanExecutor::set_goal(Goal goal) {
  const std::optional<std::string> problem = goal.run.empty() ? goal_problem(goal.target.shape, lab_.cube_types()) : std::nullopt;
  if (const auto& why = problem) {
    log_ << "mmcd: goal \"" << goal.target.name << "\" refused: " << *why << std::endl;
    result_ = {};
    result_.goal = goal.target.name;
    result_.finished = true;
    result_.failure = *why;
    return;
  }
  if (goal.run.empty()) {
    log_ << "mmcd: goal \"" << goal.target.name << "\": " << goal.target.shape.size() << " cubes, strategy "
         << planner::to_string(goal.planner.strategy) << std::endl;
  } else {
    log_ << "mmcd: goal \"" << goal.target.name << "\": a run of " << goal.run.size() << " motions"
         << fmt::format(", cost {:.1f} rad", total_cost(goal.run)) << std::endl;
  }
  goal_ = std::move(goal);
  if (phase_ == Phase::kPlanning || phase_ == Phase::kCheckingJoin) {
    planning_stale_ = true;  // begins once the running plan has stopped
    planning_stop_.request_stop();
    return;
  }
  begin_goal();
}

void PlanExecutor::begin_goal() {
  result_ = {};
  result_.goal = goal_->target.name;
  goal_wall_ = lab::LabClock::wall_seconds();
  goal_lab_ = clock_.now();
  checking_ = false;
  unstarted_ = false;
  stale_in_a_row_ = 0;
  segments_.clear();
  if (phase_ == Phase::kExecuting) hold_ = FieldState{commanded_.azimuth, Elevation::kNeutral};
  if (phase_ != Phase::kWaitingForCubes) enter(Phase::kSettling);
}

void PlanExecutor::on_state(const workspace_state_t& message) {
  const TrackedState state = tracked_state(message, lab_.cube_types().size());
  latest_shapes_ = state.shapes;
  if (state.complete) latest_ = state;
  if (phase_ != Phase::kWaitingForCubes && phase_ != Phase::kSettling && phase_ != Phase::kAwaitingHand) return;
  if (watch_.add(state)) on_stable(state);
}

void PlanExecutor::on_stable(const TrackedState& state) {
  if (phase_ == Phase::kWaitingForCubes) {
    hold_ = FieldState{state.config.field.azimuth, Elevation::kNeutral};
    log_ << "mmcd: the vision node tracks all " << state.config.cubes.size() << " cubes: " << state.shapes.to_string()
         << fmt::format("; holding the field at {:.1f}°", degrees(state.config.field.azimuth)) << std::endl;
    if (goal_) {
      enter(Phase::kSettling);
    } else {
      enter(Phase::kIdle);
    }
    return;
  }
  if (!goal_->run.empty()) {
    if (!checking_) {
      start_run(state);
    } else {
      result_.played = true;
      finish(false, "", state.shapes);
    }
    return;
  }
  if (state.shapes.contains(goal_->target.shape)) {
    finish(true, "", state.shapes);
    return;
  }
  if (phase_ == Phase::kAwaitingHand) {
    if (state.shapes == hand_shapes_ && max_displacement(state.config, hand_from_) < lab_.cube_radius()) {
      watch_.restart();  // still as they were: keep waiting
      return;
    }
    log_ << "mmcd: the table changed (" << state.shapes.to_string() << "): planning again" << std::endl;
    checking_ = false;
  }
  if (!checking_) {
    start_planning(state);
  } else if (unstarted_) {
    check_plan_start(state);
  } else {
    check_chunk(state);
  }
}

void PlanExecutor::start_run(const TrackedState& state) {
  segments_ = {Segment{"the run", std::nullopt, {Chunk{goal_->run, state.config}}, state.shapes, state.shapes}};
  segment_ = 0;
  chunk_ = 0;
  start_chunk();
}

void PlanExecutor::check_chunk(const TrackedState& state) {
  const Segment& s = segments_[segment_];
  if (state.shapes == s.expected) {
    log_ << "mmcd: " << s.label << " done: " << state.shapes.to_string() << ", as planned" << std::endl;
    if (segment_ + 1 < segments_.size()) {
      ++segment_;
      chunk_ = 0;
      local_replans_here_ = 0;
      last_local_start_.reset();
      const Segment& next = segments_[segment_];
      if (!next.join) {
        start_chunk();
        return;
      }
      start_join_check(state, motions_of(next), "");
    } else {
      replan("the plan is done, but the target is not tracked", &state);
    }
    return;
  }
  if (!s.join || state.shapes != s.before) {
    replan("after " + s.label + " the plan expected " + s.expected.to_string() + ", the vision tracks " +
               state.shapes.to_string(),
           &state);
    return;
  }
  // The join is still ahead: its rest, if the table is still where the model has it.
  std::vector<Motion> rest;
  std::string why = "its motions are done, the join has not formed";
  if (chunk_ + 1 < s.chunks.size()) {
    const double off = drift(state, s, s.chunks[chunk_].predicted);
    if (off <= lab_.executor.drift * lab_.cube_radius()) {
      for (std::size_t k = chunk_ + 1; k < s.chunks.size(); ++k) {
        rest.insert(rest.end(), s.chunks[k].motions.begin(), s.chunks[k].motions.end());
      }
      why.clear();
    } else {
      why = fmt::format("the two structures are {:.2f} r_C from the model's prediction", off / lab_.cube_radius());
    }
  }
  start_join_check(state, std::move(rest), why);
}

double PlanExecutor::drift(const TrackedState& state, const Segment& segment, const Configuration& predicted) const {
  const std::vector<Structure> structures = find_structures(state.config, lab_.sim_params.connection);
  double worst = 0.0;
  for (const Structure& st : structures) {
    if (!st.contains_cube(segment.join->cube_a) && !st.contains_cube(segment.join->cube_b)) continue;
    for (const int i : st.cubes) {
      const auto k = static_cast<std::size_t>(i);
      worst = std::max(worst, (state.config.cubes[k].pose.position - predicted.cubes[k].pose.position).norm());
    }
  }
  return worst;
}

void PlanExecutor::start_planning(const TrackedState& state, int attempt) {
  Configuration start = state.config;
  start.field = {hold_->azimuth, Elevation::kNeutral};
  for (CubeState& c : start.cubes) c.velocity.reset();  // at rest: vision velocities are noise here
  planner::GlobalPlannerOptions options;
  options.strategy = strategy_of_attempt(goal_->planner.strategy, attempt);
  planning_state_ = state;
  planning_attempt_ = attempt;
  options.timeout_s = goal_->planner.timeout_s;
  options.jobs = goal_->planner.jobs;
  options.effort = goal_->planner.effort;
  options.local = goal_->planner.local;
  planning_stop_ = std::stop_source();
  options.stop = planning_stop_.get_token();
  const Polyomino target = goal_->target.shape;
  const sim::SimParams params = lab_.sim_params;
  planning_from_ = state.seq;
  planned_from_ = start;
  planning_stale_ = false;
  planning_ = std::async(std::launch::async, [this, start, target, options, params] {
    give_way();
    PlannedGoal planned{planner::plan_global(start, target, options, params), {}};
    if (planned.plan.success) planned.segments = segments_of(planned.plan, start);
    return planned;
  });
  ++result_.plans;
  log_ << "mmcd: plan " << result_.plans << ": planning from state " << state.seq << " (" << state.shapes.to_string()
       << ")" << (attempt > 0 ? ", strategy " + std::string(planner::to_string(options.strategy)) : "") << std::endl;
  enter(Phase::kPlanning);
}

std::vector<Motion> PlanExecutor::motions_of(const Segment& segment) {
  std::vector<Motion> all;
  for (const Chunk& c : segment.chunks) all.insert(all.end(), c.motions.begin(), c.motions.end());
  return all;
}

double PlanExecutor::max_displacement(const Configuration& a, const Configuration& b) {
  if (a.cubes.size() != b.cubes.size()) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (std::size_t i = 0; i < a.cubes.size(); ++i) {
    worst = std::max(worst, (a.cubes[i].pose.position - b.cubes[i].pose.position).norm());
  }
  return worst;
}

PlanExecutor::TableSince PlanExecutor::table_since(const Configuration& planned_from) {
  const double tolerance = 2.0 * lab_.executor.stable_distance * lab_.cube_radius();
  const bool same_shapes = latest_ && latest_->shapes == shapes_of(find_structures(planned_from, lab_.sim_params.connection));
  if (same_shapes && max_displacement(latest_->config, planned_from) <= tolerance) return TableSince::kStill;
  ++result_.stale_plans;
  if (same_shapes && ++stale_in_a_row_ > kStaleInARow) {
    log_ << "mmcd: the table moved while the plan was made, " << stale_in_a_row_
         << " times in a row, its structures did not: going on from the tracked state" << std::endl;
    return TableSince::kMovedGoOn;
  }
  log_ << "mmcd: the table moved while the plan was made: planning again" << std::endl;
  return TableSince::kMovedDrop;
}

void PlanExecutor::check_plan_start(const TrackedState& state) {
  const Segment& s = segments_[segment_];
  if (state.shapes != s.before) {
    unstarted_ = false;
    replan("before " + s.label + " the plan expected " + s.before.to_string() + ", the vision tracks " + state.shapes.to_string(),
           &state);
  } else if (!s.join) {
    start_chunk();  // the settling wait; the join after it is checked as usual
  } else {
    start_join_check(state, motions_of(s), "the table moved while the plan was made");  // unstarted until a chunk streams
  }
}

std::vector<PlanExecutor::Segment> PlanExecutor::segments_of(const planner::GlobalPlan& plan,
                                                             const Configuration& from) const {
  // The model's predictions: the plan replayed in one world from the state it was made for.
  const ConnectionTolerance& tolerance = lab_.sim_params.connection;
  sim::Simulator model(from, lab_.sim_params);
  PolyominoMultiset before = shapes_of(find_structures(from, tolerance));
  const std::vector<planner::PlanSegment> parts = planner::plan_segments(plan);
  std::vector<Segment> segments;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    Segment s;
    s.label = parts[k].label;
    const std::size_t step = plan.settle.empty() ? k : k - 1;
    if (plan.settle.empty() || k > 0) s.join = plan.steps[step].option.request;
    s.chunks = predicted_chunks(model, parts[k].motions);
    s.before = before;
    s.expected = shapes_of(find_structures(*parts[k].expected, tolerance));
    before = s.expected;
    segments.push_back(std::move(s));
  }
  return segments;
}

void PlanExecutor::take_plan(PlannedGoal planned) {
  if (planning_stale_) {
    log_ << "mmcd: plan dropped: the goal changed" << std::endl;
    begin_goal();
    return;
  }
  planner::GlobalPlan& plan = planned.plan;
  log_ << "mmcd: plan " << result_.plans << ": " << (plan.success ? "success" : "failure: " + plan.failure)
       << fmt::format(", cost {:.1f} rad, planned in {:.2f} s", plan.cost, plan.planning_time_s) << ", " << plan.steps.size()
       << " steps, n_local " << plan.n_local << (plan.robust ? "" : ", not robust") << std::endl;
  const bool success = plan.success;
  const std::string failure = plan.failure;
  std::vector<int> to_separate = plan.to_separate;
  const bool exhausted = plan.exhausted;
  const bool retry = plan.timed_out || exhausted;
  segments_ = std::move(planned.segments);
  finished_plans_.push_back({std::move(plan), goal_->seq, planning_from_});
  const bool hand = lab_.executor.separation_wait > 0.0;
  if (success) moved_apart_ = false;
  if (!success && retry && planning_attempt_ + 1 < kStrategies) {
    const TrackedState again = *planning_state_;
    start_planning(again, planning_attempt_ + 1);
  } else if (!success && !to_separate.empty() && hand) {
    ask_for_hand({std::move(to_separate), false}, failure);
  } else if (!success && exhausted && hand && !moved_apart_) {
    moved_apart_ = true;
    std::vector<int> all(planned_from_.cubes.size());
    std::iota(all.begin(), all.end(), 0);
    ask_for_hand({std::move(all), true}, failure + " with every strategy");
  } else if (!success && exhausted && hand && !largest_structure(planned_from_).empty()) {
    ask_for_hand({largest_structure(planned_from_), false}, failure + " with every strategy, the structures apart");
  } else if (!success) {
    finish(false, "the planner failed: " + failure, latest_shapes_);
  } else if (segments_.empty()) {
    replan("the planner sees the target assembled, the vision does not", nullptr);
  } else {
    segment_ = 0;
    chunk_ = 0;
    local_replans_here_ = 0;
    last_local_start_.reset();
    switch (table_since(planned_from_)) {
      case TableSince::kStill: start_chunk(); break;
      case TableSince::kMovedDrop: enter(Phase::kSettling); break;
      case TableSince::kMovedGoOn:
        checking_ = true;
        unstarted_ = true;
        enter(Phase::kSettling);  // the first join is checked from the next stable state
        break;
    }
  }
}

void PlanExecutor::start_join_check(const TrackedState& state, std::vector<Motion> rest, const std::string& why) {
  const Segment& s = segments_[segment_];
  join_check_why_ = why;
  Configuration start = state.config;
  start.field = {hold_->azimuth, Elevation::kNeutral};
  for (CubeState& c : start.cubes) c.velocity.reset();  // at rest: vision velocities are noise here
  const JoinTask task{*s.join, s.before, s.expected};
  const JoinGuardOptions options{goal_->planner.local, planner::RobustnessOptions{},
                           static_cast<std::uint64_t>(state.seq) * 64 + segment_};
  const sim::SimParams params = lab_.sim_params;
  planning_stop_ = std::stop_source();
  const planner::PlanningLimits limits{std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                           std::chrono::duration<double>(goal_->planner.timeout_s)),
                                       planning_stop_.get_token()};
  planned_from_ = start;
  join_check_from_ = state.seq;
  planning_stale_ = false;
  join_check_ = std::async(std::launch::async, [this, start, rest = std::move(rest), task, options, params, limits] {
    give_way();
    CheckedJoin checked{decide_join(start, rest, task, options, params, limits), {}};
    sim::Simulator model(start, params);
    checked.chunks = predicted_chunks(model, checked.decision.motions);
    return checked;
  });
  enter(Phase::kCheckingJoin);
}

void PlanExecutor::take_join_decision(CheckedJoin checked) {
  if (planning_stale_) {
    log_ << "mmcd: plan dropped: the goal changed" << std::endl;
    begin_goal();
    return;
  }
  Segment& s = segments_[segment_];
  const JoinDecision& decision = checked.decision;
  if (decision.failed) {
    replan("the join could not be planned again from the tracked state (" + decision.failed->failure_reason() + ")",
           nullptr);
    return;
  }
  if (decision.replanned) {
    if (local_replans_here_ >= lab_.executor.max_local_replans) {
      replan("after " + std::to_string(local_replans_here_) + " local replans " + s.label + " still has not joined",
             nullptr);
      return;
    }
    // The table has not moved since the join was last planned again: the model believes in a
    // plan the table does not follow (an unstable contact, say). Plan the goal again instead,
    // with the global planner's robustness check.
    if (last_local_start_ &&
        max_displacement(planned_from_, *last_local_start_) <= lab_.executor.stable_distance * lab_.cube_radius()) {
      replan(s.label + ": the table did not move under the join planned again", nullptr);
      return;
    }
    last_local_start_ = planned_from_;
    ++local_replans_here_;
    ++result_.local_replans;
    const std::string& why = join_check_why_.empty() ? decision.why : join_check_why_;
    log_ << "mmcd: " << s.label << ": " << why << ": planned again from state " << join_check_from_ << (decision.robust ? "" : ", not robust")
         << fmt::format(", cost {:.1f} rad", total_cost(decision.motions)) << std::endl;
  }
  if (table_since(planned_from_) == TableSince::kMovedDrop) {
    checking_ = true;
    enter(Phase::kSettling);  // the next stable state is checked again, and planned from
    return;
  }
  s.chunks = std::move(checked.chunks);
  chunk_ = 0;
  start_chunk();
}

void PlanExecutor::start_chunk() {
  const Segment& s = segments_[segment_];
  const Chunk& c = s.chunks[chunk_];
  trajectory_ = expand(c.motions, *hold_, {lab_.executor.max_angular_speed, 1.0 / lab_.sim_params.time_step});
  chunk_lab_ = clock_.now();
  unstarted_ = false;
  stale_in_a_row_ = 0;
  log_ << "mmcd: " << s.label << ", part " << chunk_ + 1 << "/" << s.chunks.size() << ": " << c.motions.size()
       << " motions" << fmt::format(", {:.1f} s lab time, cost {:.1f} rad", trajectory_.duration(), total_cost(c.motions))
       << std::endl;
  enter(Phase::kExecuting);
}

void PlanExecutor::replan(const std::string& why, const TrackedState* stable) {
  ++result_.replans;
  log_ << "mmcd: departure: " << why << std::endl;
  if (result_.replans > lab_.executor.max_replans) {
    finish(false, "the world departed from the plan " + std::to_string(result_.replans) + " times; last: " + why,
           stable ? stable->shapes : latest_shapes_);
    return;
  }
  checking_ = false;
  if (stable) {
    start_planning(*stable);
  } else {
    enter(Phase::kSettling);
  }
}

void PlanExecutor::on_coil_fault(const std::string& what) {
  if (!goal_ || result_.finished) return;
  finish(false, "the coil driver latched a fault (" + what + "): the coils stay off until an operator resets them",
         latest_shapes_);
}

void PlanExecutor::finish(bool assembled, const std::string& failure, const PolyominoMultiset& shapes) {
  result_.finished = true;
  result_.assembled = assembled;
  result_.failure = failure;
  result_.final_shapes = shapes;
  result_.wall_time_s = lab::LabClock::wall_seconds() - goal_wall_;
  result_.lab_time_s = clock_.now() - goal_lab_;
  if (assembled || result_.played) {
    log_ << "mmcd: " << (assembled ? "assembled" : "played") << " \"" << result_.goal << "\""
         << fmt::format(" in {:.1f} s wall ({:.1f} s lab time)", result_.wall_time_s, result_.lab_time_s) << std::endl;
  } else {
    log_ << "mmcd: goal \"" << result_.goal << "\" failed: " << failure << std::endl;
  }
  enter(Phase::kDone);
}

std::vector<int> PlanExecutor::largest_structure(const Configuration& c) const {
  std::vector<int> largest;
  for (const Structure& st : find_structures(c, lab_.sim_params.connection)) {
    if (st.cubes.size() > std::max<std::size_t>(largest.size(), 1)) largest = st.cubes;
  }
  return largest;
}

void PlanExecutor::ask_for_hand(HandRequest request, const std::string& why) {
  ++result_.separations;
  hand_from_ = planned_from_;
  hand_shapes_ = shapes_of(find_structures(planned_from_, lab_.sim_params.connection));
  hand_why_ = why;
  hand_lab_ = clock_.now();
  log_ << "mmcd: " << why << " (" << hand_shapes_.to_string() << "): "
       << (request.whole ? "asking for the structures to be moved apart by hand, bonds kept"
                         : "no field motion parts bonded cubes; asking for cubes " + cube_list(request.cubes) +
                               " to be pulled apart by hand")
       << ", on MMC_SEPARATE" << fmt::format(" (waiting up to {:.0f} s lab time)", lab_.executor.separation_wait) << std::endl;
  hand_ = request;
  hand_requests_.push_back(std::move(request));
  enter(Phase::kAwaitingHand);
}

std::optional<FieldState> PlanExecutor::tick() {
  const double wall = lab::LabClock::wall_seconds();
  const auto ready = [](const auto& future) {
    return future.valid() && future.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
  };
  switch (phase_) {
    case Phase::kWaitingForCubes:
    case Phase::kSettling:
      if (wall - phase_wall_ > lab_.executor.state_timeout) {
        const std::string why = fmt::format("no stable state within {:.0f} s: ", lab_.executor.state_timeout) +
                                watch_.waiting_for();
        if (goal_ && !result_.finished) {
          finish(false, why, latest_shapes_);
        } else {
          log_ << "mmcd: " << why << std::endl;
          phase_wall_ = wall;
        }
      }
      break;
    case Phase::kPlanning:
      if (ready(planning_)) take_plan(planning_.get());
      break;
    case Phase::kCheckingJoin:
      if (ready(join_check_)) take_join_decision(join_check_.get());
      break;
    case Phase::kExecuting: {
      const double t = clock_.now() - chunk_lab_;
      if (t < trajectory_.duration()) {
        commanded_ = trajectory_.at(t);
        return commanded_;
      }
      if (!trajectory_.empty()) hold_ = trajectory_.samples().back().field;
      result_.executed_cost += total_cost(segments_[segment_].chunks[chunk_].motions);
      checking_ = true;
      enter(Phase::kSettling);
      break;
    }
    case Phase::kAwaitingHand:
      if (clock_.now() - hand_lab_ > lab_.executor.separation_wait) {
        finish(false,
               "the planner failed: " + hand_why_ +
                   fmt::format("; the cubes asked for were not pulled apart within {:.0f} s lab time", lab_.executor.separation_wait),
               latest_shapes_);
      }
      break;
    case Phase::kIdle:
    case Phase::kDone:
      break;
  }
  if (hold_) commanded_ = *hold_;
  return hold_;
}

std::string PlanExecutor::status() const {
  switch (phase_) {
    case Phase::kWaitingForCubes: return "waiting until the vision node tracks every cube: " + watch_.waiting_for();
    case Phase::kIdle: return "holding the field, no goal";
    case Phase::kSettling:
      if (!checking_) return "settling before planning: " + watch_.waiting_for();
      return (unstarted_ ? "checking before " : "checking after ") + segments_[segment_].label + ": " + watch_.waiting_for();
    case Phase::kPlanning: return "planning (plan " + std::to_string(result_.plans) + ")";
    case Phase::kCheckingJoin: return "checking " + segments_[segment_].label + " from the tracked state";
    case Phase::kExecuting:
      return "executing " + segments_[segment_].label +
             fmt::format(" ({:.0f} of {:.0f} s lab time)", clock_.now() - chunk_lab_, trajectory_.duration());
    case Phase::kAwaitingHand:
      return (hand_.whole ? "waiting for the structures to be moved apart by hand"
                          : "waiting for cubes " + cube_list(hand_.cubes) + " to be pulled apart by hand") +
             fmt::format(" ({:.0f} of {:.0f} s lab time)", clock_.now() - hand_lab_, lab_.executor.separation_wait);
    case Phase::kDone:
      if (result_.played) return "done: played";
      return result_.assembled ? "done: assembled" : "done: failed: " + result_.failure;
  }
  return "";
}

}  // namespace mmc::mmcd
