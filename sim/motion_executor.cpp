#include "sim/motion_executor.hpp"

namespace mmc::sim {

bool play(Simulator& sim, const FieldTrajectory& trajectory, const StepObserver& observer) {
  const double h = sim.params().time_step;
  const double end = trajectory.duration();
  // The azimuth is the trajectory's at the end of each step; the elevation that at mid-step,
  // so that an elevation change lands in the step whose middle it passes.
  for (double t = 0.0; t < end - 1e-9; t += h) {
    FieldState field = trajectory.at(t + h);
    field.elevation = trajectory.at(t + 0.5 * h).elevation;
    sim.set_field(field);
    sim.step();
    if (observer && !observer(sim)) return false;
  }
  if (!trajectory.empty()) sim.set_field(trajectory.samples().back().field);
  return true;
}

double settle(Simulator& sim, const StepObserver& observer) {
  const double start = sim.time();
  const double limit = start + sim.params().settle.max_time;
  while (!sim.is_aligned() && sim.time() < limit) {
    sim.step();
    if (observer && !observer(sim)) return -1.0;
  }
  return sim.time() - start;
}

Execution execute(Simulator& sim, const std::vector<Motion>& motions, const StepObserver& observer) {
  Execution run;
  const double start = sim.time();
  const TrajectoryOptions options = sim.params().trajectory_options();
  for (const Motion& motion : motions) {
    run.executed.push_back(motion);
    if (!play(sim, expand({motion}, sim.field(), options), observer)) {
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
