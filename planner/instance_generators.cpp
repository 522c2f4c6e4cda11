#include "planner/instance_generators.hpp"

#include <cassert>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"
#include "planner/portable_random.hpp"

namespace mmc::planner {
namespace {

using Occupancy = std::map<GridPos, CubeType>;

// A cube of `type` at `pos` would sit east–west of a cube of its own colour (they repel).
bool repels_sideways(const Occupancy& cells, GridPos pos, CubeType type) {
  for (const Face side : {Face::kEast, Face::kWest}) {
    const auto it = cells.find(pos.neighbour(side));
    if (it != cells.end() && it->second == type) return true;
  }
  return false;
}

bool has_neighbour(const Occupancy& cells, GridPos pos) {
  for (const Face f : kAllFaces) {
    if (cells.contains(pos.neighbour(f))) return true;
  }
  return false;
}

template <typename T>
const T& pick(std::mt19937_64& rng, const std::vector<T>& options) {
  assert(!options.empty());
  return options[uniform_index(rng, options.size())];
}

std::string metres(double value) {
  return fmt::format("{:.6g} m", value);
}

}  // namespace

Polyomino random_target(int cubes, int red, std::uint64_t seed) {
  if (cubes < 1 || static_cast<std::size_t>(cubes) > kMaxCubes) {
    throw UserError("random target: a target has 1 to " + std::to_string(kMaxCubes) + " cubes, not " + std::to_string(cubes));
  }
  if (red < 0 || red > cubes) {
    throw UserError("random target: the number of red cubes must be between 0 and the number of "
                    "cubes (" + std::to_string(cubes) + "), not " + std::to_string(red));
  }
  std::mt19937_64 rng(seed);
  int red_left = red;
  int blue_left = cubes - red;
  const auto draw_type = [&] {
    const bool is_red = uniform_index(rng, static_cast<std::uint64_t>(red_left + blue_left)) <
                        static_cast<std::uint64_t>(red_left);
    --(is_red ? red_left : blue_left);
    return is_red ? CubeType::kRed : CubeType::kBlue;
  };

  Occupancy placed;
  std::set<GridPos> frontier = {{0, 0}};  // empty cells next to the shape (at first: the seed)
  std::vector<GridPos> options;
  for (int k = 0; k < cubes; ++k) {
    const CubeType type = draw_type();
    options.clear();
    for (const GridPos& p : frontier) {
      if (!repels_sideways(placed, p, type)) options.push_back(p);
    }
    const GridPos pos = pick(rng, options);  // never empty: see the header
    placed.emplace(pos, type);
    frontier.erase(pos);
    for (const Face f : kAllFaces) {
      if (!placed.contains(pos.neighbour(f))) frontier.insert(pos.neighbour(f));
    }
  }
  std::vector<Cell> cells;
  for (const auto& [pos, type] : placed) cells.push_back({pos, type});
  return Polyomino(std::move(cells));
}

Configuration random_configuration(const Polyomino& target, const RandomConfigurationOptions& options,
                                   std::uint64_t seed) {
  const double r = options.cube_radius;
  const double clearance = options.wall_clearance.value_or(r);
  const Workspace& ws = options.workspace;
  if (!(r > 0.0) || !std::isfinite(r)) {
    throw UserError("random configuration: the cube radius must be positive, not " + metres(r));
  }
  if (!(ws.width > 0.0) || !(ws.height > 0.0) || !std::isfinite(ws.width) ||
      !std::isfinite(ws.height)) {
    throw UserError("random configuration: the workspace must have a positive width and height, not " +
                    metres(ws.width) + " x " + metres(ws.height));
  }
  if (!(clearance >= 0.0) || !std::isfinite(clearance)) {
    throw UserError("random configuration: the wall clearance must not be negative, not " +
                    metres(clearance));
  }

  std::mt19937_64 rng(seed);
  const double azimuth = uniform_real(rng, -kPi, kPi);
  const Vec2 east = face_direction(Face::kEast, azimuth);
  const Vec2 north = face_direction(Face::kNorth, azimuth);
  const double pitch = 2.0 * r;
  const Vec2 origin(uniform_real(rng, 0.0, ws.width), uniform_real(rng, 0.0, ws.height));

  // Cube centres must stay in [lo, hi] for the turned square to keep its clearance.
  const double margin = clearance + r * (std::abs(east.x()) + std::abs(east.y()));
  const Vec2 lo(margin, margin);
  const Vec2 hi(ws.width - margin, ws.height - margin);
  const auto centre = [&](GridPos site) {
    return Vec2(origin + pitch * (site.x * east + site.y * north));
  };
  // Every lattice site whose centre is in [lo, hi]: scan the sites that the corners of the
  // workspace span, in a fixed order.
  std::vector<GridPos> sites;
  if (lo.x() <= hi.x() && lo.y() <= hi.y()) {
    double i_min = INFINITY, i_max = -INFINITY, j_min = INFINITY, j_max = -INFINITY;
    for (const Vec2& corner : {Vec2(0, 0), Vec2(ws.width, 0), Vec2(0, ws.height), Vec2(ws.width, ws.height)}) {
      const Vec2 d = corner - origin;
      i_min = std::min(i_min, d.dot(east) / pitch);
      i_max = std::max(i_max, d.dot(east) / pitch);
      j_min = std::min(j_min, d.dot(north) / pitch);
      j_max = std::max(j_max, d.dot(north) / pitch);
    }
    for (int i = static_cast<int>(std::floor(i_min)); i <= static_cast<int>(std::ceil(i_max)); ++i) {
      for (int j = static_cast<int>(std::floor(j_min)); j <= static_cast<int>(std::ceil(j_max)); ++j) {
        const Vec2 c = centre({i, j});
        if (c.x() >= lo.x() && c.x() <= hi.x() && c.y() >= lo.y() && c.y() <= hi.y()) {
          sites.push_back({i, j});
        }
      }
    }
  }

  Configuration config;
  config.workspace = ws;
  config.cube_radius = r;
  config.field = {azimuth, Elevation::kNeutral};
  Occupancy occupied;
  std::vector<GridPos> free;
  for (const Cell& cell : target.cells()) {
    free.clear();
    for (const GridPos& site : sites) {
      if (occupied.contains(site) || repels_sideways(occupied, site, cell.type)) continue;
      if (!options.allow_contacts && has_neighbour(occupied, site)) continue;
      free.push_back(site);
    }
    if (free.empty()) {
      throw UserError("random configuration: no room for cube " + std::to_string(config.cubes.size() + 1) +
                      " of " + std::to_string(target.size()) + " in a workspace of " + metres(ws.width) +
                      " x " + metres(ws.height) + " with cube radius " + metres(r) +
                      " and wall clearance " + metres(clearance));
    }
    const GridPos site = pick(rng, free);
    occupied.emplace(site, cell.type);
    config.cubes.push_back({cell.type, Pose2{centre(site), azimuth}, std::nullopt});
  }
  return config;
}

}  // namespace mmc::planner
