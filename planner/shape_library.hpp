#pragma once
// The named target shapes of the shapes suite (docs/architecture.md, "Experiments").
//
// Rectangles are named "HxW", height × width in cubes: the suite uses 3x3, 5x2, 2x5, 10x1 (a
// column ten cubes tall) and 1x10 (a row ten cubes wide), and any other size is accepted too. The
// letters C, S, A, O, I and H and the plus sign ("plus") are drawn with 11–13 cubes each; A and O
// have a hole.
//
// Colourings (both always give valid polyominoes, since only east–west neighbours of one colour
// are invalid):
//   * checkerboard: a cell is red when x + y is even — every neighbour has the other colour;
//   * columns: columns alternate, red where x is even — east–west neighbours differ and a
//     column is one colour. A one-wide shape (10x1) is then all red, and a one-high row (1x10)
//     comes out the same as in checkerboard.
// A colouring by alternating rows would make every row of two or more cubes invalid, so it is
// not offered.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/json_io.hpp"
#include "core/polyomino.hpp"

namespace mmc::planner {

enum class Colouring { kCheckerboard, kColumns };
std::string_view to_string(Colouring colouring);  // "checkerboard", "columns"
std::optional<Colouring> parse_colouring(std::string_view text);

/// The shape called `name` ("3x3", "C", "plus", ...; letters in either case) in `colouring`,
/// named "<name> <colouring>". Throws UserError naming the known shapes for any other name.
Target named_shape(std::string_view name, Colouring colouring);

/// The names of the shapes suite: the five rectangles, then the letters and the plus sign.
std::vector<std::string> named_shape_names();

/// The shapes suite of the literature: the five rectangles in both colourings, then the letters
/// and the plus sign in checkerboard.
std::vector<Target> shapes_suite();

}  // namespace mmc::planner
