#pragma once
// The field the simulated cubes feel, from what the lab sends: coil current set-points
// (MMC_COIL_CMD) through the coils' field model, or field commands (MMC_FIELD_CMD) directly.
//
// From currents: B = M·I + b₀ (coil_driver/field_model.hpp), read back into an azimuth and the
// nearest pivoting elevation with the coil driver's own convention
// (coil_driver/field_command.hpp: field_command_of, nearest_pivot_mode). The simulator models
// a field of fixed strength, so a field weaker than `min_field` — coils off, only the earth's
// field b₀ left — is no field: the cubes keep their poses and the last field stays applied.

#include <optional>

#include <mmc/field_cmd_t.hpp>

#include "coil_driver/channels.hpp"
#include "coil_driver/field_command.hpp"
#include "coil_driver/field_model.hpp"
#include "core/configuration.hpp"

namespace mmc::sim_node {

/// The field of coil currents `current` (A), or nullopt when weaker than `min_field` (T).
std::optional<FieldState> field_from_currents(const coil::FieldModel& model, const coil::FieldCommandSettings& settings,
                                              const coil::Vec3& current, double min_field);

/// The field of a field command, or nullopt when its magnitude is below `min_field` (T) or it
/// is not a finite command. An explicit elevation angle reads as the pivoting elevation it is
/// nearest to, which needs the coils' pivot elevation (`settings`); without it such a command
/// is ignored.
std::optional<FieldState> field_from_command(const field_cmd_t& command,
                                             const std::optional<coil::FieldCommandSettings>& settings,
                                             double min_field);

}  // namespace mmc::sim_node
