#include "planner/instance_features.hpp"

#include <algorithm>
#include <limits>
#include <set>
#include <vector>

#include "planner/join_checks.hpp"
#include "planner/two_cuts.hpp"

namespace mmc::planner {

int enclosed_cells(const Polyomino& shape) {
  if (shape.empty()) return 0;
  const GridBox box = shape.bounding_box();
  // Flood the empty cells from a ring one cell outside the box; what stays dry is enclosed.
  const GridPos lo{box.min.x - 1, box.min.y - 1};
  const GridPos hi{box.max.x + 1, box.max.y + 1};
  std::set<GridPos> outside = {lo};
  std::vector<GridPos> open = {lo};
  while (!open.empty()) {
    const GridPos p = open.back();
    open.pop_back();
    for (const Face face : kAllFaces) {
      const GridPos q = p.neighbour(face);
      if (q.x < lo.x || q.y < lo.y || q.x > hi.x || q.y > hi.y || shape.contains(q)) continue;
      if (outside.insert(q).second) open.push_back(q);
    }
  }
  const int box_cells = (hi.x - lo.x + 1) * (hi.y - lo.y + 1);
  return box_cells - static_cast<int>(outside.size()) - static_cast<int>(shape.size());
}

InstanceFeatures instance_features(const Polyomino& target, const Configuration& start, double critical_distance_rc,
                                   const ConnectionTolerance& tolerance) {
  InstanceFeatures f;
  f.cubes = static_cast<int>(target.size());
  f.red_fraction = target.empty() ? 0.0 : static_cast<double>(target.count(CubeType::kRed)) / static_cast<double>(target.size());
  const double r = start.cube_radius;
  const double width = start.workspace.width / r;
  const double height = start.workspace.height / r;
  f.workspace_area_rc2 = width * height;
  f.workspace_aspect = std::max(width, height) / std::min(width, height);
  const GridBox box = target.bounding_box();
  f.target_width = box.width();
  f.target_height = box.height();
  const std::vector<CellFace> free = target.free_faces();
  f.target_perimeter = static_cast<int>(free.size());
  f.caves = static_cast<int>(std::count_if(free.begin(), free.end(), [&](const CellFace& face) { return in_cave(target, face); }));
  f.holes = enclosed_cells(target);
  f.two_cuts = target.size() < 2 ? 0 : static_cast<int>(monotone_two_cuts(target).size());

  const std::vector<Structure> structures = find_structures(start, tolerance);
  f.start_structures = static_cast<int>(structures.size());
  f.nearest_pair_rc = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < start.cubes.size(); ++i) {
    for (std::size_t j = i + 1; j < start.cubes.size(); ++j) {
      if (structure_of(structures, static_cast<int>(i)) == structure_of(structures, static_cast<int>(j))) continue;
      const double d = (start.cubes[i].pose.position - start.cubes[j].pose.position).norm() / r;
      f.nearest_pair_rc = std::min(f.nearest_pair_rc, d);
      if (d < critical_distance_rc) ++f.pairs_within_critical;
    }
  }
  if (f.start_structures < 2) f.nearest_pair_rc = 0.0;  // no pair to be near
  f.nearest_wall_rc = std::numeric_limits<double>::infinity();
  double wall_sum = 0.0;
  for (const CubeState& cube : start.cubes) {
    const Vec2 p = cube.pose.position / r;
    const double wall = std::min({p.x(), p.y(), width - p.x(), height - p.y()});
    f.nearest_wall_rc = std::min(f.nearest_wall_rc, wall);
    wall_sum += wall;
  }
  if (start.cubes.empty()) f.nearest_wall_rc = 0.0;
  f.mean_wall_rc = start.cubes.empty() ? 0.0 : wall_sum / static_cast<double>(start.cubes.size());
  return f;
}

nlohmann::ordered_json to_json(const InstanceFeatures& f) {
  return {{"n", f.cubes},
          {"red_fraction", f.red_fraction},
          {"workspace_area_rc2", f.workspace_area_rc2},
          {"workspace_aspect", f.workspace_aspect},
          {"target_width", f.target_width},
          {"target_height", f.target_height},
          {"target_perimeter", f.target_perimeter},
          {"two_cuts", f.two_cuts},
          {"caves", f.caves},
          {"holes", f.holes},
          {"nearest_pair_rc", f.nearest_pair_rc},
          {"pairs_within_critical", f.pairs_within_critical},
          {"start_structures", f.start_structures},
          {"nearest_wall_rc", f.nearest_wall_rc},
          {"mean_wall_rc", f.mean_wall_rc}};
}

InstanceFeatures instance_features_from_json(const JsonReader& in) {
  in.expect_keys({"n", "red_fraction", "workspace_area_rc2", "workspace_aspect", "target_width", "target_height",
                  "target_perimeter", "two_cuts", "caves", "holes", "nearest_pair_rc", "pairs_within_critical",
                  "start_structures", "nearest_wall_rc", "mean_wall_rc"});
  const auto count = [&](std::string_view key) {
    const int v = in.at(key).int32();
    if (v < 0) in.at(key).fail("a count must not be negative");
    return v;
  };
  InstanceFeatures f;
  f.cubes = count("n");
  f.red_fraction = in.at("red_fraction").non_negative_number();
  f.workspace_area_rc2 = in.at("workspace_area_rc2").positive_number();
  f.workspace_aspect = in.at("workspace_aspect").positive_number();
  f.target_width = count("target_width");
  f.target_height = count("target_height");
  f.target_perimeter = count("target_perimeter");
  f.two_cuts = count("two_cuts");
  f.caves = count("caves");
  f.holes = count("holes");
  f.nearest_pair_rc = in.at("nearest_pair_rc").non_negative_number();
  f.pairs_within_critical = count("pairs_within_critical");
  f.start_structures = count("start_structures");
  f.nearest_wall_rc = in.at("nearest_wall_rc").number();
  f.mean_wall_rc = in.at("mean_wall_rc").number();
  return f;
}

}  // namespace mmc::planner
