#pragma once
// Field commands: what the planner asks for — azimuth, elevation, magnitude — and the field
// vector that means.
//
// Direction convention (docs/architecture.md, "Frames and conventions"). Every cube turns its north face along the field, so
// the in-plane direction of azimuth φ is n̂(φ) = face_direction(Face::kNorth, φ) =
// (−sin φ, cos φ): φ = 0 points the field (and every cube's north face) to world +y. z is up.
//
// Elevation e is the angle of the field above the table plane; the field is
//     b = |B| · (cos e · n̂(φ), sin e).
// The cubes' north faces follow the field, so
//   * e > 0 lifts the north faces: the cubes pivot on their south edges — north-up;
//   * e < 0 lifts the south faces: the cubes pivot on their north edges — south-up.
// With a configured pivot elevation angle e_p > 0 (FieldCommandSettings::pivot_elevation):
//     neutral → e = 0,   south-up → e = −e_p (B_z < 0),   north-up → e = +e_p (B_z > 0),
// and an explicit command gives e itself, in [−π/2, π/2].

#include <optional>
#include <string>

#include "coil_driver/channels.hpp"

namespace mmc::coil {

enum class ElevationMode { kNeutral, kSouthUp, kNorthUp, kExplicit };

struct FieldCommand {
  double azimuth = 0.0;                          // rad, any finite value
  ElevationMode elevation = ElevationMode::kNeutral;
  double elevation_angle = 0.0;                  // rad, read only with kExplicit
  double magnitude = 0.0;                        // T, in [0, max_magnitude]
};

struct FieldCommandSettings {
  double max_magnitude = 0.0;    // T: larger requests are refused, not scaled
  double pivot_elevation = 0.0;  // rad in (0, π/2): the tilt of south-up and north-up
};

/// Why a command is refused (non-finite or out-of-range values), or nullopt when valid.
std::optional<std::string> field_command_problem(const FieldCommand& command,
                                                 const FieldCommandSettings& settings);

/// The elevation angle e of a valid command (see the convention above).
double elevation_angle(const FieldCommand& command, const FieldCommandSettings& settings);

/// The field vector b of a valid command, tesla.
Vec3 field_vector(const FieldCommand& command, const FieldCommandSettings& settings);

/// The inverse of field_vector: the explicit command (azimuth in (−π, π], elevation angle,
/// magnitude) whose field is `b`. A field without an in-plane part (straight up or down, or
/// zero) has no azimuth; it reads as 0.
FieldCommand field_command_of(const Vec3& b);

/// The pivoting elevation an elevation angle is nearest to: neutral (0), south-up (−e_p) or
/// north-up (+e_p) — what the cubes do in a field tilted by `elevation_angle`.
ElevationMode nearest_pivot_mode(double elevation_angle, const FieldCommandSettings& settings);

}  // namespace mmc::coil
