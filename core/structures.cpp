#include "core/structures.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <map>
#include <numeric>

namespace mmc {

std::optional<Face> connected_face(const CubeState& a, const CubeState& b, double cube_radius,
                                   const ConnectionTolerance& tolerance) {
  if (std::abs(wrap_angle(b.pose.theta - a.pose.theta)) > tolerance.heading) return std::nullopt;
  const Vec2 local = a.pose.to_local(b.pose.position);
  const double reach = tolerance.position * cube_radius;
  for (Face f : kAllFaces) {
    if ((local - 2.0 * cube_radius * face_normal(f)).squaredNorm() > reach * reach) continue;
    if (faces_attract(a.type, f, b.type)) return f;
    return std::nullopt;
  }
  return std::nullopt;
}

std::vector<Connection> find_connections(const Configuration& config,
                                         const ConnectionTolerance& tolerance) {
  // Sweep along x: only cubes whose centres are within a touching distance in x can connect.
  const auto n = static_cast<int>(config.cubes.size());
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  const auto x_of = [&](int i) { return config.cubes[static_cast<std::size_t>(i)].pose.position.x(); };
  std::sort(order.begin(), order.end(), [&](int i, int j) { return x_of(i) < x_of(j); });
  const double reach = (2.0 + tolerance.position) * config.cube_radius * 1.5;
  std::vector<Connection> connections;
  for (std::size_t k = 0; k < order.size(); ++k) {
    for (std::size_t m = k + 1; m < order.size() && x_of(order[m]) - x_of(order[k]) <= reach; ++m) {
      const int i = std::min(order[k], order[m]);
      const int j = std::max(order[k], order[m]);
      const auto face = connected_face(config.cubes[static_cast<std::size_t>(i)],
                                       config.cubes[static_cast<std::size_t>(j)],
                                       config.cube_radius, tolerance);
      if (face) connections.push_back({i, *face, j});
    }
  }
  std::sort(connections.begin(), connections.end(), [](const Connection& p, const Connection& q) {
    return std::tie(p.a, p.b) < std::tie(q.a, q.b);
  });
  return connections;
}

int Structure::cube_at(GridPos cell) const {
  for (std::size_t k = 0; k < cells.size(); ++k) {
    if (cells[k] == cell) return cubes[k];
  }
  return -1;
}

GridPos Structure::cell_of(int cube) const {
  const auto it = std::lower_bound(cubes.begin(), cubes.end(), cube);
  return cells[static_cast<std::size_t>(it - cubes.begin())];
}

bool Structure::contains_cube(int cube) const {
  return std::binary_search(cubes.begin(), cubes.end(), cube);
}

Vec2 Structure::center_of_mass(double cube_radius) const {
  return frame.to_world(shape.center_of_mass(cube_radius));
}

std::vector<Structure> find_structures(const Configuration& config,
                                       const std::vector<Connection>& connections) {
  const std::size_t n = config.cubes.size();
  // Adjacency: for each cube, (neighbour, face of this cube it touches).
  std::vector<std::vector<std::pair<int, Face>>> adjacent(n);
  for (const Connection& c : connections) {
    adjacent[static_cast<std::size_t>(c.a)].push_back({c.b, c.face_a});
    adjacent[static_cast<std::size_t>(c.b)].push_back({c.a, opposite(c.face_a)});
  }
  std::vector<bool> placed(n, false);
  std::vector<Structure> structures;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (placed[seed]) continue;
    // Breadth first from the seed; a cube whose cell is already taken (an inconsistent loop of
    // near-tolerance contacts) is left for a structure of its own.
    std::map<GridPos, int> grid;
    std::vector<int> queue = {static_cast<int>(seed)};
    std::map<int, GridPos> cell_of = {{static_cast<int>(seed), GridPos{0, 0}}};
    grid[{0, 0}] = static_cast<int>(seed);
    placed[seed] = true;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int cube = queue[head];
      for (const auto& [other, face] : adjacent[static_cast<std::size_t>(cube)]) {
        if (placed[static_cast<std::size_t>(other)]) continue;
        const GridPos cell = cell_of[cube].neighbour(face);
        if (grid.contains(cell)) continue;
        grid[cell] = other;
        cell_of[other] = cell;
        placed[static_cast<std::size_t>(other)] = true;
        queue.push_back(other);
      }
    }
    GridPos min{INT_MAX, INT_MAX};
    for (const auto& [cell, cube] : grid) min = {std::min(min.x, cell.x), std::min(min.y, cell.y)};
    Structure s;
    std::vector<Cell> cells;
    for (const auto& [cube, cell] : cell_of) {  // map order: cube index ascending
      const GridPos p{cell.x - min.x, cell.y - min.y};
      s.cubes.push_back(cube);
      s.cells.push_back(p);
      cells.push_back({p, config.cubes[static_cast<std::size_t>(cube)].type});
    }
    s.shape = Polyomino(std::move(cells));
    // Frame: mean heading relative to the first cube, then the mean implied origin.
    const double theta0 = config.cubes[static_cast<std::size_t>(s.cubes.front())].pose.theta;
    double dtheta = 0.0;
    for (int cube : s.cubes) {
      dtheta += wrap_angle(config.cubes[static_cast<std::size_t>(cube)].pose.theta - theta0);
    }
    const double theta = wrap_angle(theta0 + dtheta / static_cast<double>(s.cubes.size()));
    Vec2 origin = Vec2::Zero();
    for (std::size_t k = 0; k < s.cubes.size(); ++k) {
      const Vec2& p = config.cubes[static_cast<std::size_t>(s.cubes[k])].pose.position;
      origin += p - rotate(Polyomino::cell_center(s.cells[k], config.cube_radius), theta);
    }
    s.frame = {origin / static_cast<double>(s.cubes.size()), theta};
    structures.push_back(std::move(s));
  }
  return structures;
}

std::vector<Structure> find_structures(const Configuration& config,
                                       const ConnectionTolerance& tolerance) {
  return find_structures(config, find_connections(config, tolerance));
}

PolyominoMultiset shapes_of(const std::vector<Structure>& structures) {
  PolyominoMultiset shapes;
  for (const Structure& s : structures) shapes.add(s.shape);
  return shapes;
}

int structure_of(const std::vector<Structure>& structures, int cube) {
  for (std::size_t i = 0; i < structures.size(); ++i) {
    if (structures[i].contains_cube(cube)) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace mmc
