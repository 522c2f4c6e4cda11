#pragma once
// Polyominoes of red and blue cubes on the integer grid (docs/architecture.md, "Frames and conventions").
//
// A Polyomino is a value: a set of typed cells, always kept in canonical form (translated so
// that the smallest x and the smallest y are 0, cells sorted). Polyominoes are *fixed*: two are
// equal when they hold the same cells with the same types after translation, not rotation.
//
// Geometry is in the polyomino's own frame (x east, y north), in metres, with the centre of
// cell (0, 0) at the origin and cells 2·r_C apart.

#include <compare>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/cube.hpp"
#include "core/geometry.hpp"

namespace mmc {

struct GridPos {
  int x = 0;
  int y = 0;

  GridPos neighbour(Face face) const {
    const GridOffset o = face_offset(face);
    return {x + o.dx, y + o.dy};
  }
  GridPos shifted(GridOffset o) const { return {x + o.dx, y + o.dy}; }
  auto operator<=>(const GridPos&) const = default;
};

struct Cell {
  GridPos pos;
  CubeType type = CubeType::kRed;
  auto operator<=>(const Cell&) const = default;
};

/// One face of one cell of a polyomino.
struct CellFace {
  GridPos cell;
  Face face = Face::kNorth;
  auto operator<=>(const CellFace&) const = default;
};

struct GridBox {
  GridPos min;
  GridPos max;
  int width() const { return max.x - min.x + 1; }
  int height() const { return max.y - min.y + 1; }
};

/// The edge a structure pivots on when the field is tilted: the outer edge of its northern-most
/// (or southern-most) row, from the west-most to the east-most extent of that row.
struct PivotEdge {
  Vec2 west_end;
  Vec2 east_end;
  Vec2 midpoint() const { return 0.5 * (west_end + east_end); }
};

class Polyomino {
 public:
  /// The empty polyomino.
  Polyomino() = default;
  /// Builds the canonical form of `cells`. Throws std::invalid_argument when two cells share a
  /// position or the cells span more than kMaxSpan positions in x or y (user input is checked
  /// before it gets here; see core/json_io.hpp).
  explicit Polyomino(std::vector<Cell> cells);
  /// Far beyond any shape of at most 1000 cubes, and far from int overflow in neighbour arithmetic.
  static constexpr int kMaxSpan = 1 << 20;
  /// A single cube.
  static Polyomino single(CubeType type) { return Polyomino({Cell{{0, 0}, type}}); }

  const std::vector<Cell>& cells() const { return cells_; }
  std::size_t size() const { return cells_.size(); }
  bool empty() const { return cells_.empty(); }
  std::size_t count(CubeType type) const;

  bool contains(GridPos pos) const { return find(pos) != nullptr; }
  /// The cell at `pos`, or null.
  const Cell* find(GridPos pos) const;

  /// No east–west neighbours of the same type (they would repel: planning avoids such shapes).
  bool is_valid() const;
  /// All cells reachable from each other through shared faces.
  bool is_connected() const;
  /// Whether `face` of the cell at `cell` exists and has no neighbour.
  bool is_free(CellFace face) const;
  /// Every face without a neighbour, in cell order then N, E, S, W.
  std::vector<CellFace> free_faces() const;

  GridBox bounding_box() const;

  /// Centre of cell `pos` in the polyomino frame.
  static Vec2 cell_center(GridPos pos, double cube_radius);
  /// Mean of the cell centres (cubes have equal mass).
  Vec2 center_of_mass(double cube_radius) const;

  PivotEdge north_pivot_edge(double cube_radius) const;
  PivotEdge south_pivot_edge(double cube_radius) const;
  /// The pivot axis a: from the south pivot point to the north pivot point.
  Vec2 pivot_axis(double cube_radius) const;
  /// Displacement of one pivot-walking cycle with angle `alpha`, in the polyomino frame:
  /// d = 2·sin(α/2)·perp(a), so |d| = 2·sin(α/2)·|a| and d ⟂ a. Positive α walks to the left
  /// of the axis (west for an upright axis).
  Vec2 walk_displacement(double alpha, double cube_radius) const;

  /// Rows from north to south; 'R' red, 'B' blue, '.' empty.
  std::string to_ascii() const;
  std::size_t hash() const;

  auto operator<=>(const Polyomino&) const = default;

 private:
  std::vector<Cell> cells_;  // canonical: min x = min y = 0, sorted
};

enum class JoinStatus {
  kOk,
  kNoSuchCell,   // a face refers to a cell that is not in its polyomino
  kNotOpposite,  // the two faces do not face each other (N–S or E–W)
  kFaceNotFree,  // one of the faces already has a neighbour
  kOverlap,      // the joined shapes would put two cubes in one cell
};
std::string_view to_string(JoinStatus status);

struct JoinResult {
  JoinStatus status = JoinStatus::kOk;
  Polyomino shape;             // the joined polyomino when status is kOk
  GridOffset a_shift;          // a cell p of A is at p + a_shift in `shape`
  GridOffset b_shift;          // a cell q of B is at q + b_shift in `shape`
};

/// Joins B to A so that face `face_b` of B touches face `face_a` of A. Validity of the result
/// (same-type east–west neighbours) is not checked here; see Polyomino::is_valid.
JoinResult join(const Polyomino& a, CellFace face_a, const Polyomino& b, CellFace face_b);

}  // namespace mmc

template <>
struct std::hash<mmc::Polyomino> {
  std::size_t operator()(const mmc::Polyomino& p) const noexcept { return p.hash(); }
};
