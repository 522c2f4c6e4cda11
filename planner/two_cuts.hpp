#pragma once
// Monotone two-cuts of a polyomino (docs/architecture.md, "Global planner").
//
// What a cut is. Cell (x, y) is the unit square [x, x+1] × [y, y+1] of the plane; its four faces
// are the sides of that square, and two neighbouring cells touch along one unit edge (a *face
// pair*: the face of one cell and the opposite face of its neighbour). A *staircase* is a path
// of unit steps along the grid lines that starts and ends outside the polyomino's bounding box
// and whose steps never go both east and west, nor both north and south. Read from west to
// east it is therefore either
//   * rising:  it steps only east and north (a non-decreasing staircase), or
//   * falling: it steps only east and south (a non-increasing one);
// a straight line is both. A staircase splits the plane into two sides. It *separates* the face
// pairs whose two cells lie on different sides — the grid edges of the path with a cell of the
// polyomino on each side. It is a *monotone two-cut* when the cells on each side are non-empty
// and connected through shared faces, so that removing the separated face pairs leaves exactly
// two pieces. A cut is its set of separated face pairs: staircases that separate the same pairs
// are one cut (and the two pieces determine that set, and the other way round).
//
// The staircase may pass through holes and bays of the polyomino, where it separates nothing; a
// ring, for example, is cut in two by a staircase that crosses it twice.
//
// The literature's implementation grows its cutting paths along cube sides from each connection
// instead, so a path cannot cross the open middle of a hole wider than one cube: it misses the
// two straight cuts of the 4x4 ring (named shape O), whose halves meet by a straight translation
// like any other. That is the one difference among the named shapes (O: 3010 graph nodes here,
// 3008 there); both cuts are kept. The other way, its paths may begin inside a notch, so it also
// cuts out pieces that sit in a notch of the rest under an overhang, which only a flat slide
// along a face puts in place (its local planner has a failure for such caves). No staircase
// makes such a cut, and the graph here leaves them out: 6 of 60 random 8-12-cube targets have
// them, with 0.3-1.4 % more nodes there.
//
// Why monotone. The side of a rising staircase that lies north-west of it can be translated
// north-west (and the other side south-east) without ever overlapping, and similarly for a
// falling one; so the two pieces of a monotone cut can be brought together by a translation, the
// way the cubes meet on the table. A cut that reverses direction leaves a cave or a hole that one
// piece could not slide into.
//
// An equivalent test on the cells, used to check the enumeration: pieces A and B are split by a
// rising staircase with A on its north-west side exactly when no cell b of B lies west-or-level
// and north-or-level of a cell a of A (b.x ≤ a.x and b.y ≥ a.y); by a falling one with A on its
// north-east side when no b has b.x ≥ a.x and b.y ≥ a.y.

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "core/polyomino.hpp"

namespace mmc::planner {

/// One side of a cut, as a canonical polyomino of its own.
struct CutPiece {
  Polyomino shape;
  GridOffset shift;  // a cell p of the original polyomino is at p + shift in `shape`

  GridPos to_piece(GridPos original) const { return original.shifted(shift); }
  GridPos to_original(GridPos piece) const { return piece.shifted({-shift.dx, -shift.dy}); }
};

/// Two touching faces: `first.face` of cell `first.cell` touches `second.face` (the opposite
/// face) of the neighbouring cell `second.cell`.
struct FacePair {
  CellFace first;
  CellFace second;
  auto operator<=>(const FacePair&) const = default;
};

struct TwoCut {
  /// pieces[0] holds the first cell of the original (in canonical cell order), pieces[1] the rest.
  std::array<CutPiece, 2> pieces;
  /// The separated face pairs in the original's frame, `first` on pieces[0] and `second` on
  /// pieces[1]; north–south pairs first (the local planner prefers them), each group in cell order.
  std::vector<FacePair> face_pairs;
  bool rising = false;   // some rising staircase makes this cut
  bool falling = false;  // some falling staircase makes this cut
};

/// Staircases tried between two calls of monotone_two_cuts' `look`.
inline constexpr std::int64_t kStaircasesPerLook = 1 << 16;
/// Staircases tried before monotone_two_cuts gives up: some seconds. A random 130-cube target
/// needs about 2 s of them, but their number grows exponentially with a target's width (a
/// 160-cube one, 100 s; a 200-cube one, hours).
inline constexpr std::int64_t kMaxStaircases = std::int64_t{1} << 22;

/// Every monotone two-cut of `shape`, each once, in a fixed order (the same for equal shapes).
/// `shape` must be connected; a single cube has none. Colours play no part here. `look` is
/// called every kStaircasesPerLook staircases, so that a caller with a deadline can stop the
/// enumeration by throwing; past kMaxStaircases it throws UserError.
std::vector<TwoCut> monotone_two_cuts(const Polyomino& shape, const std::function<void()>& look = {});

}  // namespace mmc::planner
