#include "sim/neighbor_grid.hpp"

#include <algorithm>
#include <cmath>

namespace mmc::sim {

NeighborGrid::NeighborGrid(double width, double height, double distance)
    : distance_(distance),
      columns_(std::max(1, static_cast<int>(std::ceil(width / distance)))),
      rows_(std::max(1, static_cast<int>(std::ceil(height / distance)))),
      cell_start_(static_cast<std::size_t>(columns_ * rows_ + 1), 0) {}

int NeighborGrid::cell_of(const Vec2& p) const {
  const int cx = std::clamp(static_cast<int>(std::floor(p.x() / distance_)), 0, columns_ - 1);
  const int cy = std::clamp(static_cast<int>(std::floor(p.y() / distance_)), 0, rows_ - 1);
  return cy * columns_ + cx;
}

void NeighborGrid::find_pairs(const std::vector<Vec2>& positions, std::vector<std::pair<int, int>>& pairs) {
  pairs.clear();
  const std::size_t n = positions.size();
  // Counting sort of the cubes by cell.
  cube_cell_.resize(n);
  sorted_.resize(n);
  std::fill(cell_start_.begin(), cell_start_.end(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    cube_cell_[i] = cell_of(positions[i]);
    ++cell_start_[static_cast<std::size_t>(cube_cell_[i]) + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    sorted_[static_cast<std::size_t>(fill_[static_cast<std::size_t>(cube_cell_[i])]++)] = static_cast<int>(i);
  }
  const double d2 = distance_ * distance_;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = positions[i];
    const int cx = cube_cell_[i] % columns_;
    const int cy = cube_cell_[i] / columns_;
    const std::size_t first = pairs.size();
    for (int y = std::max(0, cy - 1); y <= std::min(rows_ - 1, cy + 1); ++y) {
      for (int x = std::max(0, cx - 1); x <= std::min(columns_ - 1, cx + 1); ++x) {
        const auto cell = static_cast<std::size_t>(y * columns_ + x);
        for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
          const auto j = static_cast<std::size_t>(sorted_[static_cast<std::size_t>(k)]);
          if (j > i && (positions[j] - p).squaredNorm() < d2) {
            pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
          }
        }
      }
    }
    std::sort(pairs.begin() + static_cast<std::ptrdiff_t>(first), pairs.end());
  }
}

}  // namespace mmc::sim
