#include "planner/plan_robustness.hpp"

#include "core/structures.hpp"
#include "planner/fork_join.hpp"
#include "planner/start_perturbation.hpp"
#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"

namespace mmc::planner {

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
