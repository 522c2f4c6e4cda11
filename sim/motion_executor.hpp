#pragma once
// Running field motions on a Simulator (docs/architecture.md, "Motion execution").
//
// Motions are expanded into a field trajectory (core/field_trajectory.hpp) at the simulator's
// speed limit with one sample per step, and played step by step: the field during step k is
// the trajectory's during period k, exactly as the coils get it.
//
// Two ways to run motions:
//   replay   plays the motions exactly, nothing added: what the coils do with a plan. Replaying
//            a plan's motions from its start in one simulator gives its final state bit for bit.
//   execute  plans with motions: after each rotation it waits until every structure has aligned
//            with the field (larger structures align slower), up to SettleParams::max_time, and
//            returns the motions with those waits made explicit, so that replaying what it
//            returns does exactly what it did.

#include <functional>
#include <vector>

#include "core/field_trajectory.hpp"
#include "core/motion.hpp"
#include "sim/simulator.hpp"

namespace mmc::sim {

/// Called after every step; returning false stops the execution after that step.
using StepObserver = std::function<bool(const Simulator&)>;

/// Plays `trajectory` from its start, one period per step; returns false when the observer
/// stopped it. Throws std::invalid_argument when its sample rate is not one sample per step.
bool play(Simulator& sim, const FieldTrajectory& trajectory, const StepObserver& observer = {});

/// Plays `motions` exactly from the simulator's current field; returns false when the observer
/// stopped it.
bool replay(Simulator& sim, const std::vector<Motion>& motions, const StepObserver& observer = {});

/// Holds the field until the simulator is aligned or the settle time is up. Returns the time
/// waited (s, a whole number of steps), or a negative value when the observer stopped it.
double settle(Simulator& sim, const StepObserver& observer = {});

struct Execution {
  /// The motions as executed: the input, with a Wait after each rotation for its settling.
  std::vector<Motion> executed;
  /// Motions of the input completed (all of them unless stopped).
  std::size_t completed = 0;
  bool stopped = false;
  double duration = 0.0;  // simulated seconds
};

/// Executes `motions` from the simulator's current field, settling after every rotation.
Execution execute(Simulator& sim, const std::vector<Motion>& motions, const StepObserver& observer = {});

}  // namespace mmc::sim
