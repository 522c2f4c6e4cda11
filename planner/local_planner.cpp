#include "planner/local_planner.hpp"

#include <algorithm>
#include <atomic>
#include <limits>
#include <chrono>
#include <cmath>
#include <deque>
#include <optional>
#include <tuple>

#include "core/structures.hpp"
#include "planner/alignment.hpp"
#include "planner/fork_join.hpp"
#include "planner/local_search.hpp"
#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"

namespace mmc::planner {
namespace {

struct Variant {
  bool toward = true;
  SlideIn slide_in = SlideIn::kStraight;
  double offset = 0.0;  // r_C, of a sideways slide-in's aim
  Vec2 direction{1.0, 0.0};  // of A's way in, cubes' frame (not used for straight ones)
};

// The structures holding the two connection cubes, and the faces in their own frames.
struct Parties {
  const Structure* a = nullptr;
  const Structure* b = nullptr;
  CellFace face_a;
  CellFace face_b;
};

Parties parties_of(const std::vector<Structure>& structures, const LocalRequest& r) {
  Parties p;
  for (const Structure& s : structures) {
    if (s.contains_cube(r.cube_a)) p.a = &s;
    if (s.contains_cube(r.cube_b)) p.b = &s;
  }
  p.face_a = {p.a->cell_of(r.cube_a), r.face_a};
  p.face_b = {p.b->cell_of(r.cube_b), r.face_b};
  return p;
}

bool desired_connection(const std::vector<Connection>& connections, const LocalRequest& r) {
  const Connection want = r.cube_a < r.cube_b ? Connection{r.cube_a, r.face_a, r.cube_b}
                                              : Connection{r.cube_b, r.face_b, r.cube_a};
  return std::find(connections.begin(), connections.end(), want) != connections.end();
}

// Appends a motion, folding it into the previous one when they are the same kind of motion
// (walks with the same α, consecutive waits), so plans read as the hardware runs them.
void append(std::vector<Motion>& motions, const Motion& m) {
  if (!motions.empty()) {
    if (auto* w = std::get_if<PivotWalk>(&motions.back()); w && std::holds_alternative<PivotWalk>(m) &&
                                                           std::get<PivotWalk>(m).alpha == w->alpha) {
      w->cycles += std::get<PivotWalk>(m).cycles;
      return;
    }
    if (auto* w = std::get_if<Wait>(&motions.back()); w && std::holds_alternative<Wait>(m)) {
      w->seconds += std::get<Wait>(m).seconds;
      return;
    }
  }
  motions.push_back(m);
}

LocalPlan failed(LocalOutcome outcome, JoinFailure why, const Configuration& state) {
  LocalPlan plan;
  plan.outcome = outcome;
  plan.join_failure = why;
  plan.final_state = state;
  return plan;
}

// One variant of the plan, run to its end in its own simulator.
class VariantRun {
 public:
  VariantRun(const Configuration& start, const LocalRequest& request, Variant variant,
             const LocalPlannerOptions& options, const sim::SimParams& sim_params, const MultisetFilter& accept,
             const std::atomic<double>& best_success, const PlanningLimits& limits)
      : request_(request), variant_(variant), options_(options), accept_(accept), best_success_(best_success),
        limits_(limits), sim_(start, sim_params), r_(start.cube_radius),
        budget_(options.budget_factor * (start.workspace.width + start.workspace.height)) {}

  LocalPlan run() {
    for (int round = 0; round < options_.max_rounds; ++round) {
      if (const auto end = verdict()) return *end;
      if (walked_ > budget_) return finish(LocalOutcome::kBudget);
      align(goal_for(variant_));
      if (const auto end = verdict()) return *end;
      const double distance = remaining_distance();
      const bool near = distance < options_.critical_distance * r_;
      const double alpha = near ? options_.near_alpha() : options_.far_alpha();
      const int cycles = near ? 1 : cycles_for(distance, alpha);
      if (const auto end = walk(signed_alpha(alpha), cycles)) return *end;
      if (near && options_.wait_near > 0.0) run_motion(Wait{options_.wait_near});
      if (stuck()) {
        // Straight at B, then let the magnets try.
        Variant straight = variant_;
        straight.slide_in = SlideIn::kStraight;
        align(goal_for(straight));
        run_motion(Wait{options_.stuck_wait});
        if (const auto end = verdict()) return *end;
        return finish(LocalOutcome::kStuck);
      }
    }
    return finish(LocalOutcome::kBudget);
  }

 private:
  // Success, or a reason to stop, from the current structures; nothing when the plan goes on.
  std::optional<LocalPlan> verdict() {
    if (plan_length(motions_, options_.objective) > best_success_.load()) return finish(LocalOutcome::kOutbid);
    if (limits_.stop.stop_requested()) return finish(LocalOutcome::kCancelled);
    if (limits_.deadline && std::chrono::steady_clock::now() > *limits_.deadline) return finish(LocalOutcome::kTimeout);
    const std::vector<Structure> structures = sim_.structures();
    const PolyominoMultiset shapes = shapes_of(structures);
    for (const auto& entry : shapes.entries()) {
      if (!entry.shape.is_valid()) return finish(LocalOutcome::kInvalidPolyomino);
    }
    if (accept_ && !accept_(shapes)) return finish(LocalOutcome::kRejected);
    if (desired_connection(sim_.connections(), request_)) {
      if (held_ || options_.join_hold <= 0.0) return finish(LocalOutcome::kSuccess);
      // Hold the join, then judge the workspace again: it may change while the magnets pull.
      held_ = true;
      run_motion(Wait{options_.join_hold});
      return verdict();
    }
    const Parties p = parties_of(structures, request_);
    if (p.a == p.b) return finish(LocalOutcome::kConnectedElsewhere);
    const JoinCheck check = check_join(p.a->shape, p.face_a, p.b->shape, p.face_b);
    if (check.failure != JoinFailure::kNone) return finish(LocalOutcome::kImpossible, check.failure);
    if (std::find(check.slide_ins.begin(), check.slide_ins.end(), variant_.slide_in) == check.slide_ins.end()) {
      return finish(LocalOutcome::kImpossible, JoinFailure::kNoSlideIn);
    }
    return std::nullopt;
  }

  LocalPlan finish(LocalOutcome outcome, JoinFailure why = JoinFailure::kNone) {
    LocalPlan plan;
    plan.outcome = outcome;
    plan.join_failure = why;
    plan.motions = motions_;
    plan.cost = total_cost(motions_);
    plan.final_state = sim_.snapshot();
    plan.stats.sim_steps = sim_.step_count();
    plan.stats.motions = motions_.size();
    plan.stats.distance_walked = walked_;
    plan.slide_in = variant_.slide_in;
    plan.toward = variant_.toward;
    return plan;
  }

  AlignmentGoal goal_for(const Variant& v) const {
    const std::vector<Structure> structures = sim_.structures();
    const Parties p = parties_of(structures, request_);
    AlignmentGoal g;
    g.center_a = p.a->center_of_mass(r_);
    g.center_b = p.b->center_of_mass(r_);
    g.cube_a = sim_.cube(static_cast<std::size_t>(request_.cube_a)).pose.position;
    g.cube_b = sim_.cube(static_cast<std::size_t>(request_.cube_b)).pose.position;
    g.azimuth = sim_.field().azimuth;
    if (v.slide_in == SlideIn::kStraight) {
      g.direction = face_normal(request_.face_a);
    } else {
      g.aim_offset = v.offset * r_ * face_normal(request_.face_b);
      g.direction = v.direction;
    }
    return g;
  }

  void align(const AlignmentGoal& goal) {
    const Alignment a = best_alignment(goal);
    if (std::abs(a.beta) >= options_.min_rotation) run_motion(Rotate{a.beta});
  }

  // How far cube A still has to go relative to B: to touching for straight joins, to the aim
  // point beside B for sideways ones.
  double remaining_distance() const {
    const AlignmentGoal g = goal_for(variant_);
    const double d = aim_vector_after(g, 0.0).norm();
    return variant_.slide_in == SlideIn::kStraight ? std::max(0.0, d - 2.0 * r_) : d;
  }

  // The sign of α that moves A along the aim direction (toward) or against it (away).
  double signed_alpha(double alpha) const {
    const std::vector<Structure> structures = sim_.structures();
    const Parties p = parties_of(structures, request_);
    const AlignmentGoal g = goal_for(variant_);
    const Vec2 direction = rotate(g.direction, g.azimuth);
    // Where α > 0 walks A: by itself, or, for a way in along the walk, relative to B.
    const Vec2 left = variant_.slide_in == SlideIn::kAlongTheWalk
                          ? rotate(relative_walk_direction(p.a->shape, p.b->shape), g.azimuth)
                          : perp(rotate(p.a->shape.pivot_axis(r_), p.a->frame.theta));
    const double sign = left.dot(direction) >= 0.0 ? 1.0 : -1.0;
    return (variant_.toward ? sign : -sign) * alpha;
  }

  int cycles_for(double distance, double alpha) const {
    const std::vector<Structure> structures = sim_.structures();
    const Parties p = parties_of(structures, request_);
    const double step = p.a->shape.walk_displacement(alpha, r_).norm();
    const int estimate = static_cast<int>(std::ceil(options_.walk_fraction * distance / step));
    return std::clamp(estimate, 1, options_.max_cycles_per_walk);
  }

  // Walks cycle by cycle so that the plan stops as soon as the workspace decides it.
  std::optional<LocalPlan> walk(double alpha, int cycles) {
    for (int c = 0; c < cycles; ++c) {
      run_motion(PivotWalk{alpha, 1});
      if (const auto end = verdict()) return end;
    }
    history_.push_back({cube_position(request_.cube_a), cube_position(request_.cube_b)});
    if (history_.size() > static_cast<std::size_t>(options_.stuck_window) + 1) history_.pop_front();
    return std::nullopt;
  }

  bool stuck() const {
    if (history_.size() <= static_cast<std::size_t>(options_.stuck_window)) return false;
    const double limit = options_.stuck_distance * r_;
    for (const auto& [a, b] : history_) {
      if ((a - history_.front().first).norm() > limit || (b - history_.front().second).norm() > limit) return false;
    }
    return true;
  }

  void run_motion(const Motion& m) {
    const Vec2 before = cube_position(request_.cube_a);
    const sim::Execution e = sim::execute(sim_, {m});
    for (const Motion& done : e.executed) append(motions_, done);
    if (std::holds_alternative<PivotWalk>(m)) walked_ += (cube_position(request_.cube_a) - before).norm();
  }

  Vec2 cube_position(int cube) const { return sim_.cube(static_cast<std::size_t>(cube)).pose.position; }

  LocalRequest request_;
  Variant variant_;
  const LocalPlannerOptions& options_;
  const MultisetFilter& accept_;
  const std::atomic<double>& best_success_;  // shortest success of any variant so far, or the limit
  const PlanningLimits& limits_;
  sim::Simulator sim_;
  double r_;
  double budget_;
  double walked_ = 0.0;
  bool held_ = false;  // the join has been held for join_hold
  std::vector<Motion> motions_;
  std::deque<std::pair<Vec2, Vec2>> history_;  // connection cubes after each walk
};

// Lower is more useful to the caller.
int usefulness(const LocalPlan& p) { return static_cast<int>(p.outcome); }

}  // namespace

std::string_view to_string(LocalOutcome outcome) {
  switch (outcome) {
    case LocalOutcome::kSuccess: return "success";
    case LocalOutcome::kImpossible: return "impossible";
    case LocalOutcome::kBadRequest: return "bad request";
    case LocalOutcome::kInvalidPolyomino: return "invalid polyomino created";
    case LocalOutcome::kRejected: return "workspace left the assembly graph";
    case LocalOutcome::kConnectedElsewhere: return "connected at other faces";
    case LocalOutcome::kStuck: return "stuck";
    case LocalOutcome::kBudget: return "movement budget exceeded";
    case LocalOutcome::kTimeout: return "time limit";
    case LocalOutcome::kCancelled: return "cancelled";
    case LocalOutcome::kOutbid: return "outbid by a cheaper variant";
  }
  return "?";
}

std::string LocalPlan::failure_reason() const {
  std::string text(to_string(outcome));
  if (outcome == LocalOutcome::kImpossible) text += ": " + std::string(to_string(join_failure));
  return text;
}

double plan_length(const std::vector<Motion>& motions, LocalObjective objective) {
  return objective == LocalObjective::kCost ? total_cost(motions) : static_cast<double>(count_steps(motions).total());
}

bool better_plan(const LocalPlan& a, const LocalPlan& b, LocalObjective objective) {
  const int steps_a = count_steps(a.motions).total();
  const int steps_b = count_steps(b.motions).total();
  if (objective == LocalObjective::kSteps) return std::tie(steps_a, a.cost) < std::tie(steps_b, b.cost);
  return std::tie(a.cost, steps_a) < std::tie(b.cost, steps_b);
}

LocalPlan plan_local(const Configuration& start, const LocalRequest& request, const LocalPlannerOptions& options,
                     const sim::SimParams& sim_params, const MultisetFilter& accept,
                     const PlanningLimits& limits) {
  const LocalPlan awr = plan_align_walk_realign(start, request, options, sim_params, accept, limits,
                                                std::numeric_limits<double>::infinity());
  if (options.planner == LocalPlannerKind::kAwr) return awr;
  return search_local(start, request, awr, options, sim_params, accept, limits);
}

LocalPlan plan_align_walk_realign(const Configuration& start, const LocalRequest& request,
                                  const LocalPlannerOptions& options, const sim::SimParams& sim_params,
                                  const MultisetFilter& accept, const PlanningLimits& limits, double limit) {
  const auto wall_start = std::chrono::steady_clock::now();
  const auto with_time = [&](LocalPlan plan) {
    plan.stats.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    return plan;
  };
  const auto n = static_cast<int>(start.cubes.size());
  if (request.cube_a < 0 || request.cube_a >= n || request.cube_b < 0 || request.cube_b >= n ||
      request.cube_a == request.cube_b) {
    return with_time(failed(LocalOutcome::kBadRequest, JoinFailure::kNone, start));
  }
  // Grid checks on the structures as they are: no simulation yet.
  const std::vector<Structure> structures = find_structures(start, sim_params.connection);
  if (desired_connection(find_connections(start, sim_params.connection), request)) {
    LocalPlan done = failed(LocalOutcome::kSuccess, JoinFailure::kNone, start);
    return with_time(done);
  }
  const Parties p = parties_of(structures, request);
  if (p.a == p.b) return with_time(failed(LocalOutcome::kBadRequest, JoinFailure::kNone, start));
  const JoinCheck check = check_join(p.a->shape, p.face_a, p.b->shape, p.face_b);
  if (check.failure != JoinFailure::kNone) return with_time(failed(LocalOutcome::kImpossible, check.failure, start));

  std::vector<Variant> variants;
  for (const bool toward : {true, false}) {
    for (const SlideIn s : check.slide_ins) {
      if (request.slide_in && *request.slide_in != s) continue;
      if (s == SlideIn::kAlongTheWalk) {
        for (const Vec2& way : ways_in_along_the_walk(p.a->shape, p.face_a, p.b->shape, p.face_b)) {
          variants.push_back({toward, s, options.offset, way});
        }
        continue;
      }
      const bool passes = slide_in_passes_cells(p.a->shape, p.face_a, p.b->shape, p.face_b, s);
      const double offset = passes ? std::max(options.offset, options.passing_offset) : options.offset;
      variants.push_back({toward, s, offset, {s == SlideIn::kFromWest ? 1.0 : -1.0, 0.0}});
    }
  }
  if (variants.empty()) return with_time(failed(LocalOutcome::kImpossible, JoinFailure::kNoSlideIn, start));
  std::vector<LocalPlan> plans(variants.size());
  std::atomic<double> best_success{limit};
  const auto run_one = [&](std::size_t k) {
    plans[k] = VariantRun(start, request, variants[k], options, sim_params, accept, best_success, limits).run();
    if (plans[k].success()) {
      // Lower the limit to this length unless another variant already beat it.
      const double length = plan_length(plans[k].motions, options.objective);
      double current = best_success.load();
      while (length < current && !best_success.compare_exchange_weak(current, length)) {
      }
    }
  };
  const double helper_cpu = fork_join(variants.size(), options.parallel ? static_cast<int>(variants.size()) : 1, run_one);
  // The best success (options.objective), else the most useful failure; ties go to the earlier variant.
  std::size_t best = 0;
  for (std::size_t k = 1; k < plans.size(); ++k) {
    const LocalPlan& a = plans[k];
    const LocalPlan& b = plans[best];
    const bool better = a.success() && b.success() ? better_plan(a, b, options.objective) : usefulness(a) < usefulness(b);
    if (better) best = k;
  }
  LocalPlan chosen = plans[best];
  chosen.stats.variants = static_cast<int>(plans.size());
  for (const LocalPlan& plan : plans) chosen.stats.sim_steps_total += plan.stats.sim_steps;
  chosen.stats.helper_cpu_s = helper_cpu;
  return with_time(chosen);
}

}  // namespace mmc::planner
