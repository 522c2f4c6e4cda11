#include "planner/local_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <thread>

#include "core/structures.hpp"
#include "planner/fork_join.hpp"
#include "planner/local_bound.hpp"
#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"

namespace mmc::planner {
namespace {

constexpr double kNoLimit = std::numeric_limits<double>::infinity();

// An opening: a move from the start, or none with another slide-in offset.
struct Opening {
  std::optional<Motion> move;
  double offset = 0.0;  // r_C, for the completion
};

// `sideways`: the join is north–south, so its slide-ins use the offset.
std::vector<Opening> openings_of(const LocalPlannerOptions& o, bool sideways) {
  std::vector<Opening> openings;
  for (const int cycles : o.opening_cycles) {
    openings.push_back({PivotWalk{o.far_alpha(), cycles}, o.offset});
    openings.push_back({PivotWalk{-o.far_alpha(), cycles}, o.offset});
  }
  for (const double turn : o.opening_turns) {
    openings.push_back({Rotate{turn}, o.offset});
    if (std::abs(turn - kPi) > 1e-9) openings.push_back({Rotate{-turn}, o.offset});
  }
  for (const double offset : o.opening_offsets) {
    if (sideways && offset != o.offset) openings.push_back({std::nullopt, offset});
  }
  return openings;
}

// Outcomes after which no opening can help: the grid forbids the join, the request is wrong,
// the faces are already joined, or the caller's limits are reached.
bool final_before_search(const LocalPlan& warm) {
  switch (warm.outcome) {
    case LocalOutcome::kImpossible:
    case LocalOutcome::kBadRequest:
    case LocalOutcome::kTimeout:
    case LocalOutcome::kCancelled: return true;
    case LocalOutcome::kSuccess: return warm.motions.empty();
    default: return false;
  }
}

// Whether the workspace after an opening can still be built on.
bool usable(const Configuration& state, const sim::SimParams& sim_params, const MultisetFilter& accept) {
  const PolyominoMultiset shapes = shapes_of(find_structures(state, sim_params.connection));
  for (const auto& entry : shapes.entries()) {
    if (!entry.shape.is_valid()) return false;
  }
  return !accept || accept(shapes);
}

}  // namespace

LocalPlan search_local(const Configuration& start, const LocalRequest& request, const LocalPlan& warm,
                       const LocalPlannerOptions& options, const sim::SimParams& sim_params,
                       const MultisetFilter& accept, const PlanningLimits& limits) {
  if (final_before_search(warm)) return warm;
  const auto began = std::chrono::steady_clock::now();
  const bool sideways = request.face_a == Face::kNorth || request.face_a == Face::kSouth;
  const std::vector<Opening> openings = openings_of(options, sideways);
  const double alpha_max = options.max_alpha();
  const double warm_length = plan_length(warm.motions, options.objective);

  // Each opening with its completion, when it was completed.
  std::vector<std::optional<LocalPlan>> attempts(openings.size());
  const auto attempt = [&](std::size_t k) {
    sim::Simulator sim(start, sim_params);
    const Vec2 a_before = sim.cube(static_cast<std::size_t>(request.cube_a)).pose.position;
    const sim::Execution opened =
        openings[k].move ? sim::execute(sim, {*openings[k].move}) : sim::Execution{};
    const Configuration state = sim.snapshot();
    const double opening_walked =
        openings[k].move && std::holds_alternative<PivotWalk>(*openings[k].move)
            ? (sim.cube(static_cast<std::size_t>(request.cube_a)).pose.position - a_before).norm()
            : 0.0;
    if (!usable(state, sim_params, accept)) return;
    const LocalBound bound = local_lower_bound(state, request, alpha_max, sim_params);
    double limit = kNoLimit;
    if (warm.success()) {
      const double spent = plan_length(opened.executed, options.objective);
      const double to_come = options.objective == LocalObjective::kCost ? bound.cost : static_cast<double>(bound.steps);
      if (spent + to_come >= warm_length) return;  // cannot beat the warm start
      limit = warm_length - spent;
    }
    LocalPlannerOptions completion = options;
    completion.parallel = false;
    if (openings[k].offset != options.offset) {
      // This offset for every slide-in, whether or not it passes other cells.
      completion.offset = completion.passing_offset = openings[k].offset;
    }
    LocalPlan rest = plan_align_walk_realign(state, request, completion, sim_params, accept, limits, limit);
    LocalPlan whole = rest;
    whole.motions = opened.executed;
    whole.motions.insert(whole.motions.end(), rest.motions.begin(), rest.motions.end());
    whole.cost = total_cost(whole.motions);
    whole.stats.sim_steps = sim.step_count() + rest.stats.sim_steps;
    whole.stats.sim_steps_total = sim.step_count() + rest.stats.sim_steps_total;
    whole.stats.motions = whole.motions.size();
    whole.stats.distance_walked += opening_walked;
    attempts[k] = std::move(whole);
  };
  const int jobs = options.parallel ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency())) : 1;
  const double helper_cpu = fork_join(openings.size(), jobs, attempt);

  // The best success, ties to the warm start, then to the earlier opening.
  LocalStats totals = warm.stats;
  const LocalPlan* best = &warm;
  std::optional<LocalOutcome> interrupted;
  for (const std::optional<LocalPlan>& a : attempts) {
    if (!a) continue;
    totals.sim_steps_total += a->stats.sim_steps_total;
    totals.variants += a->stats.variants;
    totals.helper_cpu_s += a->stats.helper_cpu_s;
    ++totals.openings;
    if (a->outcome == LocalOutcome::kTimeout || a->outcome == LocalOutcome::kCancelled) interrupted = a->outcome;
    if (a->success() && (!best->success() || better_plan(*a, *best, options.objective))) best = &*a;
  }
  LocalPlan chosen = *best;
  totals.sim_steps = chosen.stats.sim_steps;
  totals.motions = chosen.stats.motions;
  totals.distance_walked = chosen.stats.distance_walked;
  totals.helper_cpu_s += helper_cpu;
  totals.wall_time_s =
      warm.stats.wall_time_s + std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  chosen.stats = totals;
  if (!chosen.success() && interrupted) chosen.outcome = *interrupted;
  return chosen;
}

}  // namespace mmc::planner
