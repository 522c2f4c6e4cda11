#include "sim/motion_executor.hpp"

#include <cmath>
#include <stdexcept>

namespace mmc::sim {

bool play(Simulator& sim, const FieldTrajectory& trajectory, const StepObserver& observer) {
  if (trajectory.empty()) return true;
  if (std::abs(trajectory.sample_rate() * sim.params().time_step - 1.0) > 1e-9) {
    throw std::invalid_argument("play: the trajectory must have one sample per simulator step");
  }
  const std::int64_t periods = trajectory.periods();
  for (std::int64_t k = 0; k < periods; ++k) {
    sim.set_field(trajectory.during_period(k));
    sim.step();
    if (observer && !observer(sim)) return false;
  }
  sim.set_field(trajectory.samples().back().field);
  return true;
}

bool replay(Simulator& sim, const std::vector<Motion>& motions, const StepObserver& observer) {
  return play(sim, expand(motions, sim.field(), sim.params().trajectory_options()), observer);
}

double settle(Simulator& sim, const StepObserver& observer) {
  const auto limit = whole_periods(sim.params().settle.max_time, 1.0 / sim.params().time_step);
  std::int64_t waited = 0;
  while (!sim.is_aligned() && waited < limit) {
    sim.step();
    ++waited;
    if (observer && !observer(sim)) return -1.0;
  }
  return static_cast<double>(waited) * sim.params().time_step;
}

Execution execute(Simulator& sim, const std::vector<Motion>& motions, const StepObserver& observer) {
  Execution run;
  const double start = sim.time();
  for (const Motion& motion : motions) {
    run.executed.push_back(motion);
    if (!replay(sim, {motion}, observer)) {
      run.stopped = true;
      break;
    }
    if (std::holds_alternative<Rotate>(motion)) {
      const double waited = settle(sim, observer);
      if (waited < 0.0) {
        run.stopped = true;
        break;
      }
      if (waited > 0.0) run.executed.push_back(Wait{waited});
    }
    ++run.completed;
  }
  run.duration = sim.time() - start;
  return run;
}

}  // namespace mmc::sim
