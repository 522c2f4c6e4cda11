#pragma once
// What an instance looks like before it is planned: the features of its target and start that
// the study (docs/study.md) relates to success, planning time and cost.
//
// Every feature comes from the target, the start and the interaction range alone, so it is the
// same for the three strategies of a sample and can be computed again from any results line.
// Lengths are in cube radii r_C (cells are 2 r_C wide); the target's sizes are in cells.

#include <cstddef>

#include <nlohmann/json.hpp>

#include "core/configuration.hpp"
#include "core/json_io.hpp"
#include "core/polyomino.hpp"
#include "core/structures.hpp"

namespace mmc::planner {

struct InstanceFeatures {
  int cubes = 0;                   // n
  double red_fraction = 0.0;       // n_red / n
  double workspace_area_rc2 = 0.0;
  double workspace_aspect = 1.0;   // longer side / shorter side, ≥ 1
  int target_width = 0;            // bounding box, cells
  int target_height = 0;
  int target_perimeter = 0;        // free faces, in cube edges
  int two_cuts = 0;                // monotone two-cuts of the target (planner/two_cuts.hpp)
  int caves = 0;                   // free faces recessed between cubes of the target (join_checks.hpp)
  int holes = 0;                   // empty cells the target encloses
  double nearest_pair_rc = 0.0;    // smallest centre distance of two cubes of different start structures
  int pairs_within_critical = 0;   // such pairs closer than the magnets' critical distance
  int start_structures = 0;        // structures on the table at the start
  double nearest_wall_rc = 0.0;    // smallest distance of a cube centre to a wall
  double mean_wall_rc = 0.0;       // mean distance of the cube centres to their nearest wall

  bool operator==(const InstanceFeatures&) const = default;
};

/// The features of planning `target` from `start`, whose cubes interact within
/// `critical_distance_rc` and connect within `tolerance` (sim/sim_params.hpp).
InstanceFeatures instance_features(const Polyomino& target, const Configuration& start, double critical_distance_rc,
                                   const ConnectionTolerance& tolerance);

/// Empty cells of `shape` that no path of empty cells joins to the outside of its bounding box.
int enclosed_cells(const Polyomino& shape);

nlohmann::ordered_json to_json(const InstanceFeatures& features);
InstanceFeatures instance_features_from_json(const JsonReader& in);

}  // namespace mmc::planner
