#include "tools/mmcd/plan_executor.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "core/structures.hpp"
#include "planner/plan_replay.hpp"

namespace mmc::mmcd {
namespace {

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char text[160];
  std::snprintf(text, sizeof text, pattern, a, b, c);
  return text;
}

}  // namespace

PlanExecutor::PlanExecutor(const lab::LabConfig& lab, std::ostream& log)
    : lab_(lab),
      log_(log),
      clock_(lab.time_scale),
      phase_wall_(lab::LabClock::wall_seconds()),
      watch_(lab.cube_types().size(), lab.executor.stable_states, lab.executor.stable_distance * lab.cube_radius()) {}

PlanExecutor::~PlanExecutor() {
  planning_stop_.request_stop();
  if (planning_.valid()) planning_.wait();
}

void PlanExecutor::enter(Phase phase) {
  phase_ = phase;
  phase_wall_ = lab::LabClock::wall_seconds();
  if (phase == Phase::kSettling || phase == Phase::kWaitingForCubes) watch_.restart();
}

void PlanExecutor::set_goal(Goal goal) {
  if (const auto why = goal_problem(goal.target.shape, lab_.cube_types())) {
    log_ << "mmcd: goal \"" << goal.target.name << "\" refused: " << *why << std::endl;
    result_ = {};
    result_.goal = goal.target.name;
    result_.finished = true;
    result_.failure = *why;
    return;
  }
  log_ << "mmcd: goal \"" << goal.target.name << "\": " << goal.target.shape.size() << " cubes, strategy "
       << planner::to_string(goal.planner.strategy) << std::endl;
  goal_ = std::move(goal);
  if (phase_ == Phase::kPlanning) {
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
  segments_.clear();
  if (phase_ == Phase::kExecuting) hold_ = FieldState{commanded_.azimuth, Elevation::kNeutral};
  if (phase_ != Phase::kWaitingForCubes) enter(Phase::kSettling);
}

void PlanExecutor::on_state(const workspace_state_t& message) {
  const TrackedState state = tracked_state(message, lab_.cube_types().size());
  latest_shapes_ = state.shapes;
  if (phase_ != Phase::kWaitingForCubes && phase_ != Phase::kSettling) return;
  if (watch_.add(state)) on_stable(state);
}

void PlanExecutor::on_stable(const TrackedState& state) {
  if (phase_ == Phase::kWaitingForCubes) {
    hold_ = FieldState{state.config.field.azimuth, Elevation::kNeutral};
    log_ << "mmcd: the vision node tracks all " << state.config.cubes.size() << " cubes: " << state.shapes.to_string()
         << format("; holding the field at %.1f°", state.config.field.azimuth * 180.0 / kPi) << std::endl;
    if (goal_) {
      enter(Phase::kSettling);
    } else {
      enter(Phase::kIdle);
    }
    return;
  }
  if (state.shapes.contains(goal_->target.shape)) {
    finish(true, "", state.shapes);
    return;
  }
  if (!checking_) {
    start_planning(state);
    return;
  }
  const Segment& done = segments_[segment_];
  if (state.shapes == done.expected) {
    log_ << "mmcd: " << done.label << " done: " << state.shapes.to_string() << ", as planned" << std::endl;
    if (segment_ + 1 < segments_.size()) {
      start_segment(segment_ + 1);
    } else {
      replan("the plan is done, but the target is not tracked", &state);
    }
    return;
  }
  replan("after " + done.label + " the plan expected " + done.expected.to_string() + ", the vision tracks " +
             state.shapes.to_string(),
         &state);
}

void PlanExecutor::start_planning(const TrackedState& state) {
  Configuration start = state.config;
  start.field = {hold_->azimuth, Elevation::kNeutral};
  for (CubeState& c : start.cubes) c.velocity.reset();  // at rest: vision velocities are noise here
  planner::GlobalPlannerOptions options;
  options.strategy = goal_->planner.strategy;
  options.timeout_s = goal_->planner.timeout_s;
  options.jobs = goal_->planner.jobs;
  options.local = goal_->planner.local;
  planning_stop_ = std::stop_source();
  options.stop = planning_stop_.get_token();
  const Polyomino target = goal_->target.shape;
  const sim::SimParams params = lab_.sim_params;
  planning_from_ = state.seq;
  planning_stale_ = false;
  planning_ = std::async(std::launch::async,
                         [start, target, options, params] { return planner::plan_global(start, target, options, params); });
  ++result_.plans;
  log_ << "mmcd: plan " << result_.plans << ": planning from state " << state.seq << " (" << state.shapes.to_string()
       << ")" << std::endl;
  enter(Phase::kPlanning);
}

void PlanExecutor::take_plan(planner::GlobalPlan plan) {
  if (planning_stale_) {
    log_ << "mmcd: plan dropped: the goal changed" << std::endl;
    begin_goal();
    return;
  }
  log_ << "mmcd: plan " << result_.plans << ": " << (plan.success ? "success" : "failure: " + plan.failure)
       << format(", cost %.1f rad, planned in %.2f s", plan.cost, plan.planning_time_s) << ", " << plan.steps.size()
       << " steps, n_local " << plan.n_local << std::endl;
  const bool success = plan.success;
  const std::string failure = plan.failure;
  segments_.clear();
  if (success) {
    const ConnectionTolerance& tolerance = lab_.sim_params.connection;
    for (const planner::PlanSegment& s : planner::plan_segments(plan)) {
      segments_.push_back({s.label, s.motions, shapes_of(find_structures(*s.expected, tolerance)), total_cost(s.motions)});
    }
  }
  finished_plans_.push_back({std::move(plan), goal_->seq, planning_from_});
  if (!success) {
    finish(false, "the planner failed: " + failure, latest_shapes_);
  } else if (segments_.empty()) {
    replan("the planner sees the target assembled, the vision does not", nullptr);
  } else {
    start_segment(0);
  }
}

void PlanExecutor::start_segment(std::size_t k) {
  segment_ = k;
  const Segment& s = segments_[k];
  trajectory_ = expand(s.motions, *hold_, {lab_.executor.max_angular_speed, 1.0 / lab_.sim_params.time_step});
  segment_lab_ = clock_.now();
  log_ << "mmcd: " << s.label << ": " << s.motions.size() << " motions"
       << format(", %.1f s lab time, cost %.1f rad", trajectory_.duration(), s.cost) << std::endl;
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

void PlanExecutor::finish(bool assembled, const std::string& failure, const PolyominoMultiset& shapes) {
  result_.finished = true;
  result_.assembled = assembled;
  result_.failure = failure;
  result_.final_shapes = shapes;
  result_.wall_time_s = lab::LabClock::wall_seconds() - goal_wall_;
  result_.lab_time_s = clock_.now() - goal_lab_;
  if (assembled) {
    log_ << "mmcd: assembled \"" << result_.goal << "\""
         << format(" in %.1f s wall (%.1f s lab time)", result_.wall_time_s, result_.lab_time_s) << std::endl;
  } else {
    log_ << "mmcd: goal \"" << result_.goal << "\" failed: " << failure << std::endl;
  }
  enter(Phase::kDone);
}

std::optional<FieldState> PlanExecutor::tick() {
  const double wall = lab::LabClock::wall_seconds();
  switch (phase_) {
    case Phase::kWaitingForCubes:
    case Phase::kSettling:
      if (wall - phase_wall_ > lab_.executor.state_timeout) {
        const std::string why = format("no stable state within %.0f s: ", lab_.executor.state_timeout) +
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
      if (planning_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) take_plan(planning_.get());
      break;
    case Phase::kExecuting: {
      const double t = clock_.now() - segment_lab_;
      if (t < trajectory_.duration()) {
        commanded_ = trajectory_.at(t);
        return commanded_;
      }
      if (!trajectory_.empty()) hold_ = trajectory_.samples().back().field;
      result_.executed_cost += segments_[segment_].cost;
      checking_ = true;
      enter(Phase::kSettling);
      break;
    }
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
      return (checking_ ? "checking after " + segments_[segment_].label : std::string("settling before planning")) +
             ": " + watch_.waiting_for();
    case Phase::kPlanning: return "planning (plan " + std::to_string(result_.plans) + ")";
    case Phase::kExecuting:
      return "executing " + segments_[segment_].label +
             format(" (%.0f of %.0f s lab time)", clock_.now() - segment_lab_, trajectory_.duration());
    case Phase::kDone: return result_.assembled ? "done: assembled" : "done: failed: " + result_.failure;
  }
  return "";
}

}  // namespace mmc::mmcd
