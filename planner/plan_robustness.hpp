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
