#include "planner/join_checks.hpp"

#include <cmath>
#include <utility>

namespace mmc::planner {
namespace {

// Whether A, shifted by `step` grid cells at a time from its joined place, meets B anywhere
// along the way (A's cells are at p + a_shift in the joined frame, B's at q + b_shift).
bool path_blocked(const Polyomino& a, const Polyomino& b, const JoinResult& placed, GridOffset step) {
  const GridBox box_a = a.bounding_box();
  const GridBox box_b = b.bounding_box();
  const int reach = box_a.width() + box_a.height() + box_b.width() + box_b.height();
  for (int s = 1; s <= reach; ++s) {
    for (const Cell& c : a.cells()) {
      const GridPos p{c.pos.x + placed.a_shift.dx + s * step.dx - placed.b_shift.dx,
                      c.pos.y + placed.a_shift.dy + s * step.dy - placed.b_shift.dy};
      if (b.contains(p)) return true;
    }
  }
  return false;
}

// Whether `cell` is empty and held between at least two cubes of `shape`.
bool corner_trap(const Polyomino& shape, GridPos cell) {
  if (shape.contains(cell)) return false;
  int neighbours = 0;
  for (const Face f : {Face::kNorth, Face::kEast, Face::kSouth, Face::kWest}) neighbours += shape.contains(cell.neighbour(f));
  return neighbours >= 2;
}

// A sliding in from the side `from` (−1 west, +1 east) passes a corner trap of B beside B's face
// cell on that side, or one of A's beside A's face cell on the other (B passes A the other way).
bool passes_a_trap(const Polyomino& a, CellFace face_a, const Polyomino& b, CellFace face_b, int from) {
  return corner_trap(b, face_b.cell.shifted({from, 0})) || corner_trap(a, face_a.cell.shifted({-from, 0}));
}

}  // namespace

std::string_view to_string(JoinFailure failure) {
  switch (failure) {
    case JoinFailure::kNone: return "none";
    case JoinFailure::kFaceNotFree: return "face not free";
    case JoinFailure::kNotOpposite: return "faces not opposite";
    case JoinFailure::kOverlap: return "joined shapes overlap";
    case JoinFailure::kInvalidResult: return "joined shape invalid";
    case JoinFailure::kCave: return "face in a cave";
    case JoinFailure::kNoSlideIn: return "no free slide-in";
  }
  return "?";
}

std::string_view to_string(SlideIn slide_in) {
  switch (slide_in) {
    case SlideIn::kStraight: return "straight";
    case SlideIn::kFromWest: return "from west";
    case SlideIn::kFromEast: return "from east";
    case SlideIn::kAlongTheWalk: return "along the walk";
  }
  return "?";
}

std::optional<SlideIn> parse_slide_in(std::string_view text) {
  for (const SlideIn s : kAllSlideIns) {
    if (to_string(s) == text) return s;
  }
  return std::nullopt;
}

bool in_cave(const Polyomino& shape, CellFace face) {
  const GridPos front = face.cell.neighbour(face.face);
  const Face side = is_north_south(face.face) ? Face::kEast : Face::kNorth;
  return shape.contains(front.neighbour(side)) && shape.contains(front.neighbour(opposite(side)));
}

bool slide_in_passes_cells(const Polyomino& a, CellFace face_a, const Polyomino& b, CellFace face_b, SlideIn slide_in) {
  if (slide_in == SlideIn::kStraight) return false;
  const int ahead = slide_in == SlideIn::kFromWest ? 1 : -1;  // the way A moves, in x
  const auto row_has = [](const Polyomino& shape, GridPos face, int side) {
    for (const Cell& c : shape.cells()) {
      if (c.pos.y == face.y && (c.pos.x - face.x) * side > 0) return true;
    }
    return false;
  };
  return row_has(a, face_a.cell, ahead) || row_has(b, face_b.cell, -ahead);
}

bool way_in_is_clear(const Polyomino& a, CellFace face_a, const Polyomino& b, CellFace face_b, Vec2 direction) {
  const JoinResult placed = join(a, face_a, b, face_b);
  if (placed.status != JoinStatus::kOk || direction.norm() == 0.0) return false;
  // Back along the way in, in steps of a twentieth of a cell, until A is clear of B's box.
  const Vec2 back = -direction / direction.norm();
  const GridBox box_a = a.bounding_box();
  const GridBox box_b = b.bounding_box();
  const int reach = 20 * (box_a.width() + box_a.height() + box_b.width() + box_b.height());
  for (int s = 1; s <= reach; ++s) {
    const Vec2 shift = back * (s / 20.0);
    for (const Cell& c : a.cells()) {
      const Vec2 p = Vec2(c.pos.x + placed.a_shift.dx - placed.b_shift.dx, c.pos.y + placed.a_shift.dy - placed.b_shift.dy) + shift;
      for (const Cell& q : b.cells()) {
        if (std::abs(p.x() - q.pos.x) < 1.0 - 1e-9 && std::abs(p.y() - q.pos.y) < 1.0 - 1e-9) return false;
      }
    }
  }
  return true;
}

Vec2 relative_walk_direction(const Polyomino& a, const Polyomino& b) {
  const Vec2 w = perp(a.pivot_axis(1.0) - b.pivot_axis(1.0));
  return w.norm() > 1e-12 ? Vec2(w / w.norm()) : Vec2::Zero();
}

std::vector<Vec2> ways_in_along_the_walk(const Polyomino& a, CellFace face_a, const Polyomino& b, CellFace face_b) {
  const Vec2 w = relative_walk_direction(a, b);
  if (w.norm() == 0.0) return {};
  const Vec2 toward_b = face_normal(face_a.face);
  const Vec2 tangent = perp(toward_b);
  std::vector<Vec2> ways;
  for (const Vec2& way : {w, Vec2(-w)}) {
    if (way.dot(toward_b) < -1e-9) continue;
    const double across = is_north_south(face_a.face) ? way.dot(toward_b) : std::abs(way.dot(tangent));
    if (across < kMinWalkSine) continue;
    if (way_in_is_clear(a, face_a, b, face_b, way)) ways.push_back(way);
  }
  return ways;
}

JoinCheck check_join(const Polyomino& a, CellFace face_a, const Polyomino& b, CellFace face_b) {
  JoinCheck check;
  const JoinResult placed = join(a, face_a, b, face_b);
  switch (placed.status) {
    case JoinStatus::kOk: break;
    case JoinStatus::kNoSuchCell:
    case JoinStatus::kFaceNotFree: check.failure = JoinFailure::kFaceNotFree; return check;
    case JoinStatus::kNotOpposite: check.failure = JoinFailure::kNotOpposite; return check;
    case JoinStatus::kOverlap: check.failure = JoinFailure::kOverlap; return check;
  }
  check.joined = placed.shape;
  if (!placed.shape.is_valid()) {
    check.failure = JoinFailure::kInvalidResult;
    return check;
  }
  if (in_cave(a, face_a) || in_cave(b, face_b)) {
    check.failure = JoinFailure::kCave;
    return check;
  }
  if (!is_north_south(face_a.face)) {
    // A comes straight at B: from B's side of A's face, A moves along face_a's normal, so
    // before that it sat farther back, opposite to the normal.
    const GridOffset n = face_offset(face_a.face);
    if (!path_blocked(a, b, placed, {-n.dx, -n.dy})) check.slide_ins.push_back(SlideIn::kStraight);
  } else {
    std::vector<SlideIn> trapped;
    for (const auto& [side, from] : {std::pair{SlideIn::kFromWest, -1}, std::pair{SlideIn::kFromEast, 1}}) {
      if (path_blocked(a, b, placed, {from, 0})) continue;
      (passes_a_trap(a, face_a, b, face_b, from) ? trapped : check.slide_ins).push_back(side);
    }
    if (check.slide_ins.empty()) check.slide_ins = trapped;
  }
  if (!ways_in_along_the_walk(a, face_a, b, face_b).empty()) check.slide_ins.push_back(SlideIn::kAlongTheWalk);
  if (check.slide_ins.empty()) check.failure = JoinFailure::kNoSlideIn;
  return check;
}

}  // namespace mmc::planner
