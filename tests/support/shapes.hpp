#pragma once
// Writing polyominoes in tests as rows of text, north first: 'R' red, 'B' blue, '.' empty.

#include <string>
#include <vector>

#include "core/polyomino.hpp"

namespace mmc::testing {

inline Polyomino shape_from_rows(const std::vector<std::string>& rows) {
  std::vector<Cell> cells;
  const int height = static_cast<int>(rows.size());
  for (int r = 0; r < height; ++r) {
    for (int x = 0; x < static_cast<int>(rows[static_cast<std::size_t>(r)].size()); ++x) {
      const char c = rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(x)];
      if (c == '.') continue;
      cells.push_back({{x, height - 1 - r}, c == 'R' ? CubeType::kRed : CubeType::kBlue});
    }
  }
  return Polyomino(std::move(cells));
}

}  // namespace mmc::testing
