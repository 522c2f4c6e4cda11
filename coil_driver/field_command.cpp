#include "coil_driver/field_command.hpp"

#include <cassert>
#include <cmath>

#include <fmt/format.h>

#include "core/cube.hpp"
#include "core/geometry.hpp"

namespace mmc::coil {

std::optional<std::string> field_command_problem(const FieldCommand& command,
                                                 const FieldCommandSettings& settings) {
  if (!std::isfinite(command.azimuth)) return "azimuth is not a finite number";
  if (!std::isfinite(command.magnitude)) return "magnitude is not a finite number";
  if (command.magnitude < 0.0 || command.magnitude > settings.max_magnitude) {
    return fmt::format("magnitude {:.6g} T is outside [0, {:.6g}] T", command.magnitude, settings.max_magnitude);
  }
  switch (command.elevation) {
    case ElevationMode::kNeutral:
    case ElevationMode::kSouthUp:
    case ElevationMode::kNorthUp:
      return std::nullopt;
    case ElevationMode::kExplicit:
      if (!std::isfinite(command.elevation_angle)) return "elevation angle is not a finite number";
      if (std::abs(command.elevation_angle) > kPi / 2.0) {
        return fmt::format("elevation angle {:.6g} rad is outside [-pi/2, pi/2]", command.elevation_angle);
      }
      return std::nullopt;
  }
  return "unknown elevation mode";
}

double elevation_angle(const FieldCommand& command, const FieldCommandSettings& settings) {
  switch (command.elevation) {
    case ElevationMode::kNeutral: return 0.0;
    case ElevationMode::kSouthUp: return -settings.pivot_elevation;
    case ElevationMode::kNorthUp: return settings.pivot_elevation;
    case ElevationMode::kExplicit: return command.elevation_angle;
  }
  assert(false && "unknown elevation mode");
  return 0.0;
}

Vec3 field_vector(const FieldCommand& command, const FieldCommandSettings& settings) {
  assert(!field_command_problem(command, settings));
  const double e = elevation_angle(command, settings);
  const Vec2 n = face_direction(Face::kNorth, command.azimuth);
  return command.magnitude * Vec3(std::cos(e) * n.x(), std::cos(e) * n.y(), std::sin(e));
}

FieldCommand field_command_of(const Vec3& b) {
  const double horizontal = std::hypot(b.x(), b.y());
  // n̂(φ) = (−sin φ, cos φ), so φ = atan2(−b_x, b_y).
  const double azimuth = horizontal > 0.0 ? std::atan2(-b.x(), b.y()) : 0.0;
  return {azimuth, ElevationMode::kExplicit, std::atan2(b.z(), horizontal), b.norm()};
}

ElevationMode nearest_pivot_mode(double elevation_angle, const FieldCommandSettings& settings) {
  assert(settings.pivot_elevation > 0.0);
  const double half = 0.5 * settings.pivot_elevation;
  if (elevation_angle <= -half) return ElevationMode::kSouthUp;
  if (elevation_angle >= half) return ElevationMode::kNorthUp;
  return ElevationMode::kNeutral;
}

}  // namespace mmc::coil
