#pragma once
// Grid checks of a requested join, made before any simulation (docs/architecture.md, "Local planner").
//
// Joining face `face_a` of structure A to face `face_b` of structure B can be impossible on
// the grid alone: the faces are taken or do not face each other, the joined shapes would
// overlap or form an invalid polyomino, a face sits in a cave, or A has no free way in.
// Each of these is a named failure, so a planner knows why without simulating a step.

#include <optional>
#include <string_view>
#include <vector>

#include "core/geometry.hpp"
#include "core/polyomino.hpp"

namespace mmc::planner {

enum class JoinFailure {
  kNone,
  kFaceNotFree,     // a face already has a neighbour (or names no cell)
  kNotOpposite,     // the faces are not N–S or E–W opposites
  kOverlap,         // the joined shapes would put two cubes in one cell
  kInvalidResult,   // the joined shape has same-type east–west neighbours
  kCave,            // a face is recessed between cubes of its own structure
  kNoSlideIn,       // no free straight way for A into place
};
std::string_view to_string(JoinFailure failure);

/// How A enters its place relative to B. East–west joins approach straight along the face
/// normal; north–south joins slide in sideways from the west or the east, so that the
/// magnets pull the faces together only once they are level. Where the two pivot axes differ,
/// the pair walks relative to each other along one fixed direction of the cubes' frame (often
/// a diagonal); coming in along it from A's side of the join passes no other cell of B's row
/// at the join's height (kAlongTheWalk).
enum class SlideIn { kStraight, kFromWest, kFromEast, kAlongTheWalk };
inline constexpr SlideIn kAllSlideIns[] = {SlideIn::kStraight, SlideIn::kFromWest, SlideIn::kFromEast,
                                           SlideIn::kAlongTheWalk};
std::string_view to_string(SlideIn slide_in);
/// The way in that to_string names `text`, if any.
std::optional<SlideIn> parse_slide_in(std::string_view text);

struct JoinCheck {
  JoinFailure failure = JoinFailure::kNone;
  Polyomino joined;               // the result, when the faces can be joined at all
  std::vector<SlideIn> slide_ins;  // the admissible ways in (empty on failure)
};

/// Whether `face` of a cell is recessed: the empty cell in front of it has cubes of the same
/// polyomino on both of its sides across the face direction.
bool in_cave(const Polyomino& shape, CellFace face);

/// Whether A sliding in from the side `slide_in` comes level with another cell pair first: a
/// cell of A's face row ahead of A's face cell, or a cell of B's face row behind B's, passes the
/// other structure's face cell at the join's height, where north–south faces snap. False for
/// straight ways in.
bool slide_in_passes_cells(const Polyomino& a, CellFace face_a, const Polyomino& b, CellFace face_b, SlideIn slide_in);

/// Whether A, moving along `direction` (the cubes' frame; any length) into its place joined to
/// B, overlaps B nowhere on the way: a way in that need not follow the grid. False when the
/// faces cannot be joined.
bool way_in_is_clear(const Polyomino& a, CellFace face_a, const Polyomino& b, CellFace face_b, Vec2 direction);

/// The unit direction, in the cubes' frame, in which a walking cycle with α > 0 moves A
/// relative to B while neither touches a wall: at right angles to the difference of the two
/// pivot axes (Polyomino::walk_displacement). Zero when the axes are equal: such a pair moves
/// relative to each other only at walls.
Vec2 relative_walk_direction(const Polyomino& a, const Polyomino& b);

/// A way in along the walk must cross the face's tangent at least this steeply (the sine of
/// the angle; 0.25 is 14.5°): shallower, it is the sideways or straight way in again.
inline constexpr double kMinWalkSine = 0.25;

/// The directions (unit, cubes' frame) of the admissible ways in along the walk: ±the relative
/// walking direction, from A's side of the join (never moving A away from B's face), at
/// least kMinWalkSine across the face's tangent line for north–south joins and off the face
/// normal for east–west ones, and clear of B (way_in_is_clear). Empty when there is none.
std::vector<Vec2> ways_in_along_the_walk(const Polyomino& a, CellFace face_a, const Polyomino& b, CellFace face_b);

/// Runs every grid check of joining A's `face_a` to B's `face_b`, in the order of
/// JoinFailure, and lists the admissible slide-in directions. A sideways slide-in passes just
/// beside the face it joins; where the cell there is empty but held between two cubes of the
/// structure (a corner, as beside the top of an L), the magnets of those two cubes pull the
/// passing cube into the corner instead ("connected at other faces"). Such a way in is listed
/// only when no other is free. The way in along the walk comes last, when there is one.
JoinCheck check_join(const Polyomino& a, CellFace face_a, const Polyomino& b, CellFace face_b);

}  // namespace mmc::planner
