#include "core/polyomino.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cmath>
#include <stdexcept>

namespace mmc {
namespace {

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  // splitmix64 finaliser over the running value: cheap and well spread.
  h ^= v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h ^= h >> 30;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27;
  h *= 0x94d049bb133111ebULL;
  h ^= h >> 31;
  return h;
}

// The row of cells with the given y: west-most and east-most x.
std::pair<int, int> row_extent(const std::vector<Cell>& cells, int y) {
  int west = INT_MAX;
  int east = INT_MIN;
  for (const Cell& c : cells) {
    if (c.pos.y != y) continue;
    west = std::min(west, c.pos.x);
    east = std::max(east, c.pos.x);
  }
  return {west, east};
}

PivotEdge row_edge(const std::vector<Cell>& cells, int y, double side, double cube_radius) {
  const auto [west, east] = row_extent(cells, y);
  const double edge_y = 2.0 * cube_radius * (y + 0.5 * side);
  return {{2.0 * cube_radius * (west - 0.5), edge_y}, {2.0 * cube_radius * (east + 0.5), edge_y}};
}

}  // namespace

Polyomino::Polyomino(std::vector<Cell> cells) : cells_(std::move(cells)) {
  if (cells_.empty()) return;
  int min_x = INT_MAX;
  int min_y = INT_MAX;
  int max_x = INT_MIN;
  int max_y = INT_MIN;
  for (const Cell& c : cells_) {
    min_x = std::min(min_x, c.pos.x);
    min_y = std::min(min_y, c.pos.y);
    max_x = std::max(max_x, c.pos.x);
    max_y = std::max(max_y, c.pos.y);
  }
  if (std::int64_t{max_x} - min_x > kMaxSpan || std::int64_t{max_y} - min_y > kMaxSpan) {
    throw std::invalid_argument("Polyomino: cells spread over more than " + std::to_string(kMaxSpan) + " positions");
  }
  for (Cell& c : cells_) c.pos = {c.pos.x - min_x, c.pos.y - min_y};
  std::sort(cells_.begin(), cells_.end());
  const auto same_pos = [](const Cell& a, const Cell& b) { return a.pos == b.pos; };
  if (std::adjacent_find(cells_.begin(), cells_.end(), same_pos) != cells_.end()) {
    throw std::invalid_argument("Polyomino: two cells at the same position");
  }
}

std::size_t Polyomino::count(CubeType type) const {
  return static_cast<std::size_t>(
      std::count_if(cells_.begin(), cells_.end(), [&](const Cell& c) { return c.type == type; }));
}

const Cell* Polyomino::find(GridPos pos) const {
  const auto it = std::lower_bound(cells_.begin(), cells_.end(), pos,
                                   [](const Cell& c, const GridPos& p) { return c.pos < p; });
  return it != cells_.end() && it->pos == pos ? &*it : nullptr;
}

bool Polyomino::is_valid() const {
  for (const Cell& c : cells_) {
    const Cell* east = find(c.pos.neighbour(Face::kEast));
    if (east != nullptr && east->type == c.type) return false;
  }
  return true;
}

bool Polyomino::is_connected() const {
  if (cells_.empty()) return true;
  std::vector<bool> seen(cells_.size(), false);
  std::vector<std::size_t> stack = {0};
  seen[0] = true;
  std::size_t reached = 1;
  while (!stack.empty()) {
    const GridPos pos = cells_[stack.back()].pos;
    stack.pop_back();
    for (Face f : kAllFaces) {
      const Cell* n = find(pos.neighbour(f));
      if (n == nullptr) continue;
      const auto index = static_cast<std::size_t>(n - cells_.data());
      if (seen[index]) continue;
      seen[index] = true;
      ++reached;
      stack.push_back(index);
    }
  }
  return reached == cells_.size();
}

bool Polyomino::is_free(CellFace face) const {
  return contains(face.cell) && !contains(face.cell.neighbour(face.face));
}

std::vector<CellFace> Polyomino::free_faces() const {
  std::vector<CellFace> faces;
  for (const Cell& c : cells_) {
    for (Face f : kAllFaces) {
      if (!contains(c.pos.neighbour(f))) faces.push_back({c.pos, f});
    }
  }
  return faces;
}

GridBox Polyomino::bounding_box() const {
  GridBox box{{INT_MAX, INT_MAX}, {INT_MIN, INT_MIN}};
  for (const Cell& c : cells_) {
    box.min = {std::min(box.min.x, c.pos.x), std::min(box.min.y, c.pos.y)};
    box.max = {std::max(box.max.x, c.pos.x), std::max(box.max.y, c.pos.y)};
  }
  return box;
}

Vec2 Polyomino::cell_center(GridPos pos, double cube_radius) {
  return {2.0 * cube_radius * pos.x, 2.0 * cube_radius * pos.y};
}

Vec2 Polyomino::center_of_mass(double cube_radius) const {
  Vec2 sum = Vec2::Zero();
  for (const Cell& c : cells_) sum += cell_center(c.pos, cube_radius);
  return cells_.empty() ? sum : Vec2(sum / static_cast<double>(cells_.size()));
}

PivotEdge Polyomino::north_pivot_edge(double cube_radius) const {
  return row_edge(cells_, bounding_box().max.y, +1.0, cube_radius);
}

PivotEdge Polyomino::south_pivot_edge(double cube_radius) const {
  return row_edge(cells_, bounding_box().min.y, -1.0, cube_radius);
}

Vec2 Polyomino::pivot_axis(double cube_radius) const {
  return north_pivot_edge(cube_radius).midpoint() - south_pivot_edge(cube_radius).midpoint();
}

Vec2 Polyomino::walk_displacement(double alpha, double cube_radius) const {
  return 2.0 * std::sin(0.5 * alpha) * perp(pivot_axis(cube_radius));
}

std::string Polyomino::to_ascii() const {
  if (cells_.empty()) return "";
  const GridBox box = bounding_box();
  std::string out;
  for (int y = box.max.y; y >= box.min.y; --y) {
    for (int x = box.min.x; x <= box.max.x; ++x) {
      const Cell* c = find({x, y});
      out += c == nullptr ? '.' : (c->type == CubeType::kRed ? 'R' : 'B');
    }
    out += '\n';
  }
  return out;
}

std::size_t Polyomino::hash() const {
  std::uint64_t h = cells_.size();
  for (const Cell& c : cells_) {
    const auto packed = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.pos.x)) << 33) ^
                        (static_cast<std::uint64_t>(static_cast<std::uint32_t>(c.pos.y)) << 1) ^
                        static_cast<std::uint64_t>(c.type == CubeType::kBlue);
    h = mix(h, packed);
  }
  return static_cast<std::size_t>(h);
}

std::string_view to_string(JoinStatus status) {
  switch (status) {
    case JoinStatus::kOk: return "ok";
    case JoinStatus::kNoSuchCell: return "no such cell";
    case JoinStatus::kNotOpposite: return "faces not opposite";
    case JoinStatus::kFaceNotFree: return "face not free";
    case JoinStatus::kOverlap: return "overlap";
  }
  return "?";
}

JoinResult join(const Polyomino& a, CellFace face_a, const Polyomino& b, CellFace face_b) {
  JoinResult result;
  if (!a.contains(face_a.cell) || !b.contains(face_b.cell)) {
    result.status = JoinStatus::kNoSuchCell;
    return result;
  }
  if (face_b.face != opposite(face_a.face)) {
    result.status = JoinStatus::kNotOpposite;
    return result;
  }
  if (!a.is_free(face_a) || !b.is_free(face_b)) {
    result.status = JoinStatus::kFaceNotFree;
    return result;
  }
  // B's cell goes to the neighbour of A's cell across face_a.
  const GridPos target = face_a.cell.neighbour(face_a.face);
  const GridOffset b_to_a{target.x - face_b.cell.x, target.y - face_b.cell.y};
  std::vector<Cell> cells = a.cells();
  for (const Cell& c : b.cells()) {
    const GridPos p = c.pos.shifted(b_to_a);
    if (a.contains(p)) {
      result.status = JoinStatus::kOverlap;
      return result;
    }
    cells.push_back({p, c.type});
  }
  int min_x = INT_MAX;
  int min_y = INT_MAX;
  for (const Cell& c : cells) {
    min_x = std::min(min_x, c.pos.x);
    min_y = std::min(min_y, c.pos.y);
  }
  result.a_shift = {-min_x, -min_y};
  result.b_shift = {b_to_a.dx - min_x, b_to_a.dy - min_y};
  result.shape = Polyomino(std::move(cells));
  return result;
}

}  // namespace mmc
