#pragma once
// Search over macro-actions for the cheapest join: the reference optimum of local problems
// (docs/architecture.md, "Local planner").
//
// From the start, every macro (followed by a settling wait) is simulated from every state in
// order of the measure spent so far, cheapest first (Dijkstra's order), or, `guided`, of that
// plus the lower bound of planner/local_bound.hpp from the state (A*). A state where the faces
// asked for are joined is a goal, and the search ends when a goal is first in that order. Since
// the bound is never above the cost still to come, both orders give the same optimum; the
// guided one looks at far fewer states. The unguided one is what checks the bound.
// States whose cubes are all within `merge_distance` and `merge_heading` of a state already
// expanded as cheaply are not expanded again: the optimum is over that merged state space, so it
// is exact only up to the merge. It is exponential in the depth, so it is for small problems
// only: it tells how far the planners' plans are from the best plan made of the same macros.

#include <cstddef>
#include <optional>
#include <vector>

#include "core/configuration.hpp"
#include "core/motion.hpp"
#include "planner/local_planner.hpp"
#include "sim/sim_params.hpp"

namespace mmc::planner {

struct ExhaustiveSearchDef {
  /// The moves a plan is made of; each is followed by a Wait of `settle`.
  std::vector<Motion> macros;
  double settle = 0.5;                     // s
  LocalObjective measure = LocalObjective::kCost;  // cost (rad) or steps
  /// Plans costlier than this are not looked at.
  double cap = 10.0;
  /// Give up once this many states have been expanded.
  std::size_t max_expanded = 50000;
  double merge_distance = 0.05;            // r_C
  double merge_heading = radians(1.0);     // rad
  /// Order states by spent + lower bound (A*) instead of spent alone.
  bool guided = false;
};

struct ExhaustiveResult {
  std::optional<double> optimum;  // the least measure of a join; none when not found
  std::vector<Motion> motions;    // that plan, settling waits included
  std::size_t expanded = 0;       // states expanded
  /// No plan of the macros costs less than this: the optimum when found, else the least
  /// spent (+ bound, guided) of the states left when it gave up, the cap when none was left.
  double proven_below = 0.0;
  bool gave_up = false;           // stopped at max_expanded before finding a join or exhausting the cap
};

/// Walks of one cycle at ±each α (rad) and rotations by ±each turn (rad): the usual macro set.
std::vector<Motion> walk_and_turn_macros(const std::vector<double>& alphas, const std::vector<double>& turns);

/// The cheapest join of `request`'s faces from `start` made of `def.macros`.
ExhaustiveResult exhaustive_search(const Configuration& start, const LocalRequest& request,
                                   const ExhaustiveSearchDef& def, const sim::SimParams& sim_params = {});

}  // namespace mmc::planner
