#pragma once
// Every constant of the local planner, with its unit and default (docs/architecture.md, "Planning").
// Lengths are in cube radii r_C, angles in radians, times in seconds.

#include <algorithm>
#include <filesystem>
#include <vector>
#include <optional>
#include <string_view>

#include <nlohmann/json_fwd.hpp>

#include "core/geometry.hpp"
#include "core/json_reader.hpp"

namespace mmc::planner {

/// Align–Walk–Realign alone, or a search that also completes each of a set of opening moves
/// with it and keeps the best plan (planner/local_search.hpp).
enum class LocalPlannerKind { kAwr, kSearch };
/// What "best" means among successes: the lowest cost (rad) first, or the fewest steps first.
enum class LocalObjective { kCost, kSteps };
std::string_view to_string(LocalPlannerKind kind);    // "awr", "search"
std::string_view to_string(LocalObjective objective);  // "cost", "steps"
std::optional<LocalPlannerKind> local_planner_kind_from(std::string_view text);
std::optional<LocalObjective> local_objective_from(std::string_view text);

struct LocalPlannerOptions {
  LocalPlannerKind planner = LocalPlannerKind::kAwr;
  LocalObjective objective = LocalObjective::kCost;
  /// The search's opening moves: walks of this many cycles at ±alpha_far...
  std::vector<int> opening_cycles = {2, 5};
  /// ...and rotations by ± each of these angles (rad; π once)...
  std::vector<double> opening_turns = {radians(45.0), radians(90.0), radians(180.0)};
  /// ...and, from the start itself, Align–Walk–Realign with each of these `offset`s (r_C): where
  /// a sideways slide-in passes other faces too closely, a wider one may not.
  std::vector<double> opening_offsets = {2.6, 3.0};
  /// Within this distance (r_C) of the aim the planner walks in small steps and waits, so
  /// that the magnets pull the faces together.
  double critical_distance = 5.0;
  /// North–south joins aim A at a point this far (r_C) from B's cube across B's face: a bit
  /// more than touching, so A slides in level with B before the magnets close the gap.
  double offset = 2.3;
  /// A slide-in that passes other cells at the join's height (planner/join_checks.hpp) aims at
  /// least this far (r_C): there, north–south faces that come level on the way do not snap,
  /// and the magnets still close the gap once the faces asked for are level.
  double passing_offset = 3.2;
  /// Pivot-walking angle far from the aim, and near it...
  double alpha_far = radians(40.0);
  double alpha_near = radians(15.0);
  /// ...and the same when the objective is steps. Larger angles walk farther per cycle at about
  /// the same cost per distance: a cycle costs 2α and walks 2·sin(α/2)·|a|, so 2.04/|a| rad per
  /// r_C at 40°, 2.09/|a| at 60°.
  double steps_alpha_far = radians(60.0);
  double steps_alpha_near = radians(30.0);
  /// Wait after each walk near the aim (s).
  double wait_near = 0.5;
  /// Once the faces join, hold the field this long (s) before the plan ends: on a table a
  /// little behind the model the magnets still close the last gap, so the open-loop plan
  /// holds there too (a start moved by 0.1 r_C lags the model by up to ~0.4 r_C here).
  double join_hold = 1.0;
  /// Each walk covers this fraction of the estimated cycles to the aim before realigning...
  double walk_fraction = 0.5;
  /// ...and at most this many cycles.
  int max_cycles_per_walk = 12;
  /// Rotations smaller than this (rad) are skipped: realigning would cost more than it gains.
  double min_rotation = radians(2.0);
  /// Stuck: neither connection cube moved more than `stuck_distance` (r_C) over the last
  /// `stuck_window` walks. The planner then aligns straight and waits `stuck_wait` before
  /// giving up.
  int stuck_window = 4;
  double stuck_distance = 0.3;
  double stuck_wait = 3.0;
  /// Movement budget: connection cube A may travel at most this times (width + height).
  double budget_factor = 2.0;
  /// Hard cap on align–walk rounds, a guard behind the budget.
  int max_rounds = 300;
  /// Run the variants on threads (the result does not depend on it).
  bool parallel = true;

  /// The walking angles the objective uses, far from the aim and near it, and the larger.
  double far_alpha() const { return objective == LocalObjective::kSteps ? steps_alpha_far : alpha_far; }
  double near_alpha() const { return objective == LocalObjective::kSteps ? steps_alpha_near : alpha_near; }
  double max_alpha() const { return std::max(far_alpha(), near_alpha()); }
};

LocalPlannerOptions local_planner_options_from_json(const JsonReader& in);
LocalPlannerOptions read_local_planner_options_file(const std::filesystem::path& path);
nlohmann::json to_json(const LocalPlannerOptions& options);

}  // namespace mmc::planner
