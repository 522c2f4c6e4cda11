#pragma once
// Does an open-loop plan survive the table's noise? A plan replayed (sim::replay, nothing
// added) from starts whose structures sit a little elsewhere — as after a camera error of that
// size, or a slightly different placement by hand — either still assembles its target or not.

#include <cstdint>
#include <vector>

#include "core/configuration.hpp"
#include "core/motion.hpp"
#include "core/polyomino.hpp"
#include "sim/sim_params.hpp"

namespace mmc::planner {

/// Open-loop plans must survive a table that is not exactly the model. A plan survives when its
/// motions, replayed from `replays` copies of its start with every structure moved by at most
/// `perturbation_rc` (perturb_state in planner/start_perturbation.hpp), end with the same
/// structures (the same cubes in the same shapes) as the plan itself and with no cube farther
/// than `max_deviation_rc` from its place in the plan: a plan that turns a small error into a
/// large one leaves the next joins to chance.
struct RobustnessOptions {
  int replays = 4;                // 0: every plan survives, unchecked
  double perturbation_rc = 0.1;   // r_C
  double max_deviation_rc = 0.3;  // r_C
};

/// Whether `motions`, planned from `from` to end in `planned_end`, survive perturbation as
/// `options` says. Copy k is seeded by `seed` and k, so the answer is the same on any thread.
bool survives_perturbation(const Configuration& from, const std::vector<Motion>& motions,
                           const Configuration& planned_end, const RobustnessOptions& options, std::uint64_t seed,
                           const sim::SimParams& sim_params);

/// The open-loop fraction of a whole plan: how often it still assembles its target.
struct RobustnessCheck {
  double perturbation = 0.0;  // largest displacement of a start structure, m
  int replays = 0;
  int assembled = 0;  // replays whose end holds the target
  double fraction() const { return replays > 0 ? static_cast<double>(assembled) / replays : 0.0; }
  bool operator==(const RobustnessCheck&) const = default;
};

/// Replays `motions` from `replays` copies of `start`, each moved by at most `perturbation`
/// (planner/start_perturbation.hpp; copy k uses a seed derived from `seed` and k), on up to
/// `jobs` threads. Deterministic whatever `jobs` is.
RobustnessCheck check_robustness(const Configuration& start, const std::vector<Motion>& motions,
                                 const Polyomino& target, double perturbation, int replays, std::uint64_t seed,
                                 const sim::SimParams& sim_params = {}, int jobs = 1);

}  // namespace mmc::planner
