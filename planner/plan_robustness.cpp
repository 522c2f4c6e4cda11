#include "planner/plan_robustness.hpp"

#include <algorithm>
#include <utility>

#include "core/structures.hpp"
#include "planner/fork_join.hpp"
#include "planner/start_perturbation.hpp"
#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"

namespace mmc::planner {
namespace {

// The structures as sets of cubes with their shapes.
std::vector<std::pair<std::vector<int>, Polyomino>> partition(const Configuration& config, const ConnectionTolerance& t) {
  std::vector<std::pair<std::vector<int>, Polyomino>> parts;
  for (Structure& s : find_structures(config, t)) {
    std::sort(s.cubes.begin(), s.cubes.end());
    parts.emplace_back(std::move(s.cubes), std::move(s.shape));
  }
  std::sort(parts.begin(), parts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return parts;
}

}  // namespace

bool survives_perturbation(const Configuration& from, const std::vector<Motion>& motions,
                           const Configuration& planned_end, const RobustnessOptions& options, std::uint64_t seed,
                           const sim::SimParams& sim_params) {
  const auto expected = partition(planned_end, sim_params.connection);
  const double r = from.cube_radius;
  for (int k = 0; k < options.replays; ++k) {
    const Configuration moved =
        perturb_state(from, options.perturbation_rc * r, seed * 7919 + static_cast<std::uint64_t>(k), sim_params.connection);
    sim::Simulator sim(moved, sim_params);
    sim::replay(sim, motions);
    const Configuration end = sim.snapshot();
    if (partition(end, sim_params.connection) != expected) return false;
    for (std::size_t i = 0; i < end.cubes.size(); ++i) {
      if ((end.cubes[i].pose.position - planned_end.cubes[i].pose.position).norm() > options.max_deviation_rc * r) {
        return false;
      }
    }
  }
  return true;
}

RobustnessCheck check_robustness(const Configuration& start, const std::vector<Motion>& motions,
                                 const Polyomino& target, double perturbation, int replays, std::uint64_t seed,
                                 const sim::SimParams& sim_params, int jobs) {
  std::vector<char> assembled(static_cast<std::size_t>(std::max(0, replays)), 0);
  fork_join(assembled.size(), jobs, [&](std::size_t k) {
    const Configuration moved =
        perturb_start(start, perturbation, 0.5 * start.cube_radius, seed * 1000003 + k, sim_params.connection);
    sim::Simulator sim(moved, sim_params);
    sim::replay(sim, motions);
    assembled[k] = shapes_of(find_structures(sim.snapshot(), sim_params.connection)).contains(target);
  });
  RobustnessCheck check{perturbation, replays, 0};
  for (const char a : assembled) check.assembled += a;
  return check;
}

}  // namespace mmc::planner
