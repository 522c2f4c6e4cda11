#pragma once
// A workspace state: the walled table, the field, and every cube's pose (docs/formats.md).
//
// Cube order is identity: the i-th cube of any configuration a tool writes is the i-th cube of
// the configuration it read. Connections are derived from poses (core/structures.hpp), never
// stored.

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/cube.hpp"
#include "core/geometry.hpp"

namespace mmc {

/// Field elevation: neutral (in plane), south pole lifted (structures pivot on the north edge
/// of their northern-most row), or north pole lifted (south edge of the southern-most row).
enum class Elevation { kNeutral, kSouthUp, kNorthUp };
std::string_view to_string(Elevation elevation);  // "neutral", "south-up", "north-up"
std::optional<Elevation> parse_elevation(std::string_view text);

struct FieldState {
  double azimuth = 0.0;  // rad; every cube's north face aligns with it
  Elevation elevation = Elevation::kNeutral;
  bool operator==(const FieldState&) const = default;
};

/// The rectangle inside the walls, lower-left inner corner at the origin, in metres.
struct Workspace {
  double width = 0.0;
  double height = 0.0;
  bool operator==(const Workspace&) const = default;
};

struct CubeState {
  CubeType type = CubeType::kRed;
  Pose2 pose;                      // centre and heading of the cube
  std::optional<Twist2> velocity;  // present in simulator snapshots
  bool operator==(const CubeState&) const = default;
};

/// Two cubes whose bond broke a moment ago: they may bond again only after `steps` more
/// simulator steps (sim/sim_params.hpp, BondParams::rebond_delay). Part of a simulator snapshot,
/// because it decides what the next steps do.
struct BondCooldown {
  int a = 0;  // cube indices, a < b
  int b = 0;
  std::int64_t steps = 0;
  bool operator==(const BondCooldown&) const = default;
};

// What a configuration may hold (files refuse more; docs/formats.md, "Configuration").
inline constexpr std::size_t kMaxCubes = 1000;
inline constexpr double kMinCubeRadius = 1e-5;  // m
inline constexpr double kMaxCubeRadius = 0.1;   // m
inline constexpr double kMaxWorkspace = 1e4;    // cube radii, each side

struct Configuration {
  Workspace workspace;
  double cube_radius = 0.0;  // half the cube edge, metres
  FieldState field;
  std::vector<CubeState> cubes;
  /// Present in simulator snapshots only, sorted by cube pair.
  std::vector<BondCooldown> bond_cooldowns;
  bool operator==(const Configuration&) const = default;
};

}  // namespace mmc
