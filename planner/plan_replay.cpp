#include "planner/plan_replay.hpp"

#include <algorithm>

#include "core/structures.hpp"
#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"

namespace mmc::planner {

bool PlanReplay::exact() const {
  return std::all_of(segments.begin(), segments.end(), [](const SegmentReplay& s) { return s.exact; });
}

std::string step_label(const LocalRequest& r, std::size_t index, std::size_t count) {
  return "step " + std::to_string(index + 1) + "/" + std::to_string(count) + " (cube " + std::to_string(r.cube_a) +
         ":" + std::string(to_string(r.face_a)) + " to cube " + std::to_string(r.cube_b) + ":" +
         std::string(to_string(r.face_b)) + ")";
}

std::vector<PlanSegment> plan_segments(const GlobalPlan& plan) {
  std::vector<PlanSegment> segments;
  if (!plan.settle.empty()) segments.push_back({"settling", plan.settle, plan.settled_state});
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const PlanStep& step = plan.steps[k];
    segments.push_back({step_label(step.option.request, k, plan.steps.size()), step.plan.motions, step.plan.final_state});
  }
  return segments;
}

PlanReplay replay_segments(const Configuration& start, const std::vector<PlanSegment>& segments,
                           const sim::SimParams& sim_params) {
  PlanReplay result;
  sim::Simulator sim(start, sim_params);
  for (const PlanSegment& segment : segments) {
    sim::replay(sim, segment.motions);
    SegmentReplay s;
    s.reached = sim.snapshot();
    if (segment.expected) {
      const auto shapes = [&](const Configuration& c) { return shapes_of(find_structures(c, sim_params.connection)); };
      s.exact = s.reached == *segment.expected;
      s.shapes_as_expected = shapes(s.reached) == shapes(*segment.expected);
    }
    result.segments.push_back(std::move(s));
  }
  result.final_state = sim.snapshot();
  return result;
}

}  // namespace mmc::planner
