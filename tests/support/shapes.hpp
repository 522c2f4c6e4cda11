#pragma once
// Writing polyominoes in tests as rows of text, north first: 'R' red, 'B' blue, '.' empty.

#include <string>
#include <utility>
#include <vector>

#include "core/configuration.hpp"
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

/// The cubes of `shape` with its frame (the centre of cell (0, 0)) at `frame`.
inline std::vector<CubeState> place_shape(const Polyomino& shape, const Pose2& frame, double cube_radius) {
  std::vector<CubeState> cubes;
  for (const Cell& c : shape.cells()) {
    cubes.push_back({c.type, frame.compose(Pose2{Polyomino::cell_center(c.pos, cube_radius), 0.0}), std::nullopt});
  }
  return cubes;
}

/// An empty workspace of width × height cube radii, the field at `azimuth`.
inline Configuration empty_workspace(double width_rc, double height_rc, double cube_radius, double azimuth = 0.0) {
  Configuration c;
  c.workspace = {width_rc * cube_radius, height_rc * cube_radius};
  c.cube_radius = cube_radius;
  c.field = {azimuth, Elevation::kNeutral};
  return c;
}

/// A workspace of width × height cube radii, field at 0, holding each shape with its frame at
/// a position given in cube radii.
inline Configuration scene_of(const std::vector<std::pair<Polyomino, Vec2>>& parts, double width_rc,
                              double height_rc, double cube_radius) {
  Configuration c = empty_workspace(width_rc, height_rc, cube_radius, 0.0);
  for (const auto& [shape, at] : parts) {
    const auto cubes = place_shape(shape, {at * cube_radius, 0.0}, cube_radius);
    c.cubes.insert(c.cubes.end(), cubes.begin(), cubes.end());
  }
  return c;
}

}  // namespace mmc::testing
