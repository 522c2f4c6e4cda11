#include "tools/lab/daemon/join_guard.hpp"

#include "core/structures.hpp"
#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"

namespace mmc::mmcd {
namespace {

bool survives(const Configuration& from, const std::vector<Motion>& motions, const Configuration& end,
              const JoinGuardOptions& options, const sim::SimParams& sim_params) {
  return planner::survives_perturbation(from, motions, end, options.robustness, options.seed, sim_params);
}

}  // namespace

JoinDecision decide_join(const Configuration& tracked, const std::vector<Motion>& rest, const JoinTask& task,
                         const JoinGuardOptions& options, const sim::SimParams& sim_params,
                         const planner::PlanningLimits& limits) {
  JoinDecision decision;
  if (rest.empty()) {
    decision.why = "no motions of the join left to keep";
  } else {
    sim::Simulator model(tracked, sim_params);
    sim::replay(model, rest);
    const Configuration end = model.snapshot();
    const PolyominoMultiset shapes = shapes_of(find_structures(end, sim_params.connection));
    if (shapes != task.after) {
      decision.why = "from the tracked state the rest of the join ends with " + shapes.to_string();
    } else if (!survives(tracked, rest, end, options, sim_params)) {
      decision.why = "from the tracked state the rest of the join does not survive perturbation";
    } else {
      decision.motions = rest;
      decision.robust = true;
      return decision;
    }
  }
  // While it joins, the workspace may only hold the structures it had, or the join's result.
  const planner::MultisetFilter accept = [&task](const PolyominoMultiset& m) {
    return m == task.before || m == task.after;
  };
  planner::LocalPlan chosen = planner::plan_local(tracked, task.request, options.local, sim_params, accept, limits);
  decision.replanned = true;
  if (!chosen.success()) {
    decision.failed = std::move(chosen);
    return decision;
  }
  decision.robust = survives(tracked, chosen.motions, chosen.final_state, options, sim_params);
  if (!decision.robust && !task.request.slide_in) {
    for (const planner::SlideIn way : planner::kAllSlideIns) {
      if (way == chosen.slide_in) continue;
      planner::LocalRequest only = task.request;
      only.slide_in = way;
      planner::LocalPlan other = planner::plan_local(tracked, only, options.local, sim_params, accept, limits);
      if (other.success() && survives(tracked, other.motions, other.final_state, options, sim_params)) {
        chosen = std::move(other);
        decision.robust = true;
        break;
      }
    }
  }
  decision.motions = std::move(chosen.motions);
  return decision;
}

}  // namespace mmc::mmcd
