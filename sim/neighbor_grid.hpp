#pragma once
// Finding the cube pairs close enough to interact without testing all pairs: a uniform grid
// over the workspace with cells as wide as the interaction distance, so each cube only looks
// at the 3×3 cells around it.

#include <utility>
#include <vector>

#include "core/geometry.hpp"

namespace mmc::sim {

class NeighborGrid {
 public:
  /// A grid over [0, width] × [0, height] for pairs closer than `distance`.
  NeighborGrid(double width, double height, double distance);

  /// Every pair (i, j), i < j, of `positions` closer than the distance, ordered by i then j.
  /// Positions outside the rectangle are clamped into its border cells.
  void find_pairs(const std::vector<Vec2>& positions, std::vector<std::pair<int, int>>& pairs);

 private:
  int cell_of(const Vec2& p) const;

  double distance_;
  int columns_;
  int rows_;
  std::vector<std::pair<int, int>> by_cell_;  // (cell, cube), sorted: work grows with cubes, not cells
};

}  // namespace mmc::sim
