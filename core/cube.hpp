#pragma once
// Cubes, their faces and magnets (docs/architecture.md, "Frames and conventions").
//
// A cube has a magnet in each of its four side faces. The north face shows a north pole and
// the south face a south pole; east and west show north on a red cube and south on a blue one.
// Two touching faces attract when they show opposite poles, so north–south neighbours always
// attract and east–west neighbours attract only when their types differ.

#include <array>
#include <optional>
#include <string_view>

#include "core/geometry.hpp"

namespace mmc {

enum class CubeType { kRed, kBlue };

enum class Face { kNorth, kEast, kSouth, kWest };
inline constexpr std::array<Face, 4> kAllFaces = {Face::kNorth, Face::kEast, Face::kSouth,
                                                  Face::kWest};

enum class Pole { kNorth, kSouth };

/// The integer offset from a cell to its neighbour across `face`, in the cube's own frame.
struct GridOffset {
  int dx = 0;
  int dy = 0;
};

Face opposite(Face face);
GridOffset face_offset(Face face);
/// Unit vector of `face` in the cube's own frame (north = +y, east = +x).
Vec2 face_normal(Face face);
/// Unit vector of `face` in the world frame for a cube turned by `theta` (for example the
/// field azimuth, to which every cube aligns).
Vec2 face_direction(Face face, double theta);
/// True for the north and south faces.
bool is_north_south(Face face);

/// The pole a cube of `type` shows on `face`.
Pole magnet_pole(CubeType type, Face face);
/// Whether face `face_a` of a cube of `type_a` attracts the opposite face of a cube of
/// `type_b` placed across it.
bool faces_attract(CubeType type_a, Face face_a, CubeType type_b);

std::string_view to_string(CubeType type);   // "red", "blue"
std::string_view to_string(Face face);       // "N", "E", "S", "W"
std::optional<CubeType> parse_cube_type(std::string_view text);
/// Accepts "N", "E", "S", "W" and the words "north", ... in any case.
std::optional<Face> parse_face(std::string_view text);

}  // namespace mmc
