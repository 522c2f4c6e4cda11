#pragma once
// Running field motions on a Simulator (ARCHITECTURE §5, "Motion execution").
//
// Each motion is expanded into a field trajectory (core/field_trajectory.hpp) at the
// simulator's speed limit, one sample per step, and played step by step. After a rotation the
// executor waits until every structure has aligned with the field (larger structures align
// slower), up to SettleParams::max_time. The motions as the hardware must replay them — with
// those waits made explicit — are returned, so a plan found in simulation can be run on the
// coils unchanged.

#include <functional>
#include <vector>

#include "core/field_trajectory.hpp"
#include "core/motion.hpp"
#include "sim/simulator.hpp"

namespace mmc::sim {

/// Called after every step; returning false stops the execution after that step.
using StepObserver = std::function<bool(const Simulator&)>;

/// Plays `trajectory` from its start; returns false when the observer stopped it.
bool play(Simulator& sim, const FieldTrajectory& trajectory, const StepObserver& observer = {});

/// Holds the field until the simulator is aligned or the settle time is up. Returns the time
/// waited (s), or a negative value when the observer stopped it.
double settle(Simulator& sim, const StepObserver& observer = {});

struct Execution {
  /// The motions as executed: the input, with a Wait after each rotation for its settling.
  std::vector<Motion> executed;
  /// Motions of the input completed (all of them unless stopped).
  std::size_t completed = 0;
  bool stopped = false;
  double duration = 0.0;  // simulated seconds
};

/// Executes `motions` from the simulator's current field.
Execution execute(Simulator& sim, const std::vector<Motion>& motions, const StepObserver& observer = {});

}  // namespace mmc::sim
