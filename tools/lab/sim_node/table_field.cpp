#include "tools/lab/sim_node/table_field.hpp"

#include <cmath>

#include "tools/lab/lcm_bridge/convert.hpp"

namespace mmc::sim_node {
namespace {

Elevation core_elevation(coil::ElevationMode mode) {
  switch (mode) {
    case coil::ElevationMode::kSouthUp: return Elevation::kSouthUp;
    case coil::ElevationMode::kNorthUp: return Elevation::kNorthUp;
    case coil::ElevationMode::kNeutral:
    case coil::ElevationMode::kExplicit: break;
  }
  return Elevation::kNeutral;
}

}  // namespace

std::optional<FieldState> field_from_currents(const coil::FieldModel& model, const coil::FieldCommandSettings& settings,
                                              const coil::Vec3& current, double min_field) {
  if (!current.allFinite()) return std::nullopt;
  const coil::FieldCommand felt = coil::field_command_of(model.field(current));
  if (felt.magnitude < min_field) return std::nullopt;
  return FieldState{felt.azimuth, core_elevation(coil::nearest_pivot_mode(felt.elevation_angle, settings))};
}

std::optional<FieldState> field_from_command(const field_cmd_t& command,
                                             const std::optional<coil::FieldCommandSettings>& settings,
                                             double min_field) {
  if (!std::isfinite(command.azimuth) || !std::isfinite(command.magnitude) || command.magnitude < min_field) {
    return std::nullopt;
  }
  if (command.elevation != field_cmd_t::ELEVATION_EXPLICIT) {
    return FieldState{command.azimuth, lcm_bridge::elevation_from_lcm(command.elevation)};
  }
  if (!settings || !std::isfinite(command.elevation_angle)) return std::nullopt;
  return FieldState{command.azimuth, core_elevation(coil::nearest_pivot_mode(command.elevation_angle, *settings))};
}

}  // namespace mmc::sim_node
