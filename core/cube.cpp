#include "core/cube.hpp"

#include <algorithm>
#include <cctype>
#include <string>

namespace mmc {

Face opposite(Face face) {
  switch (face) {
    case Face::kNorth: return Face::kSouth;
    case Face::kEast: return Face::kWest;
    case Face::kSouth: return Face::kNorth;
    case Face::kWest: return Face::kEast;
  }
  return face;
}

GridOffset face_offset(Face face) {
  switch (face) {
    case Face::kNorth: return {0, 1};
    case Face::kEast: return {1, 0};
    case Face::kSouth: return {0, -1};
    case Face::kWest: return {-1, 0};
  }
  return {};
}

Vec2 face_normal(Face face) {
  const GridOffset o = face_offset(face);
  return {static_cast<double>(o.dx), static_cast<double>(o.dy)};
}

Vec2 face_direction(Face face, double theta) { return rotate(face_normal(face), theta); }

bool is_north_south(Face face) { return face == Face::kNorth || face == Face::kSouth; }

Pole magnet_pole(CubeType type, Face face) {
  switch (face) {
    case Face::kNorth: return Pole::kNorth;
    case Face::kSouth: return Pole::kSouth;
    case Face::kEast:
    case Face::kWest: return type == CubeType::kRed ? Pole::kNorth : Pole::kSouth;
  }
  return Pole::kNorth;
}

bool faces_attract(CubeType type_a, Face face_a, CubeType type_b) {
  return magnet_pole(type_a, face_a) != magnet_pole(type_b, opposite(face_a));
}

std::string_view to_string(CubeType type) { return type == CubeType::kRed ? "red" : "blue"; }

std::string_view to_string(Face face) {
  switch (face) {
    case Face::kNorth: return "N";
    case Face::kEast: return "E";
    case Face::kSouth: return "S";
    case Face::kWest: return "W";
  }
  return "?";
}

std::optional<CubeType> parse_cube_type(std::string_view text) {
  if (text == "red") return CubeType::kRed;
  if (text == "blue") return CubeType::kBlue;
  return std::nullopt;
}

std::optional<Face> parse_face(std::string_view text) {
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower == "n" || lower == "north") return Face::kNorth;
  if (lower == "e" || lower == "east") return Face::kEast;
  if (lower == "s" || lower == "south") return Face::kSouth;
  if (lower == "w" || lower == "west") return Face::kWest;
  return std::nullopt;
}

}  // namespace mmc
