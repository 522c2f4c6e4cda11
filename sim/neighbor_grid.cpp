#include "sim/neighbor_grid.hpp"

#include <algorithm>
#include <cmath>

namespace mmc::sim {

NeighborGrid::NeighborGrid(double width, double height, double distance)
    : distance_(distance),
      columns_(std::max(1, static_cast<int>(std::ceil(width / distance)))),
      rows_(std::max(1, static_cast<int>(std::ceil(height / distance)))) {}

int NeighborGrid::cell_of(const Vec2& p) const {
  const int cx = std::clamp(static_cast<int>(std::floor(p.x() / distance_)), 0, columns_ - 1);
  const int cy = std::clamp(static_cast<int>(std::floor(p.y() / distance_)), 0, rows_ - 1);
  return cy * columns_ + cx;
}

void NeighborGrid::find_pairs(const std::vector<Vec2>& positions, std::vector<std::pair<int, int>>& pairs) {
  pairs.clear();
  const std::size_t n = positions.size();
  by_cell_.resize(n);
  for (std::size_t i = 0; i < n; ++i) by_cell_[i] = {cell_of(positions[i]), static_cast<int>(i)};
  std::sort(by_cell_.begin(), by_cell_.end());
  const double d2 = distance_ * distance_;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& p = positions[i];
    const int c = cell_of(p);
    const int cx = c % columns_;
    const int cy = c / columns_;
    const std::size_t first = pairs.size();
    for (int y = std::max(0, cy - 1); y <= std::min(rows_ - 1, cy + 1); ++y) {
      // The three cells of a row are consecutive cell numbers: one range of the sorted list.
      const int lo = y * columns_ + std::max(0, cx - 1);
      const int hi = y * columns_ + std::min(columns_ - 1, cx + 1);
      auto it = std::lower_bound(by_cell_.begin(), by_cell_.end(), std::pair<int, int>{lo, -1});
      for (; it != by_cell_.end() && it->first <= hi; ++it) {
        const auto j = static_cast<std::size_t>(it->second);
        if (j > i && (positions[j] - p).squaredNorm() < d2) pairs.emplace_back(static_cast<int>(i), static_cast<int>(j));
      }
    }
    std::sort(pairs.begin() + static_cast<std::ptrdiff_t>(first), pairs.end());
  }
}

}  // namespace mmc::sim
