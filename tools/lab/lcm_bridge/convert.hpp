#pragma once
// Conversions between LCM messages (lcm_types/) and core types: the one place that knows both.
// Messages carry SI units, like the core types, so conversions never scale.

#include <cstdint>
#include <vector>

#include <mmc/field_cmd_t.hpp>
#include <mmc/goal_t.hpp>
#include <mmc/motion_t.hpp>
#include <mmc/workspace_state_t.hpp>

#include "core/configuration.hpp"
#include "core/json_io.hpp"
#include "core/motion.hpp"
#include "core/polyomino_multiset.hpp"
#include "core/structures.hpp"

namespace mmc::lcm_bridge {

/// Message header fields every publisher fills.
struct Stamp {
  std::int64_t utime = 0;
  std::int64_t seq = 0;
};

// The readers are strict: a code from the bus that names nothing is an error
// (std::invalid_argument, a rejected message), never a silent default.
std::int8_t to_lcm(CubeType type);
CubeType cube_type_from_lcm(std::int8_t type);
std::int8_t to_lcm(Elevation elevation);
/// ELEVATION_EXPLICIT (an elevation angle) has no core counterpart: an error too.
Elevation elevation_from_lcm(std::int8_t elevation);

/// A workspace state with its structures (cube ids are configuration indices).
workspace_state_t to_lcm(const Configuration& config, const std::vector<Structure>& structures,
                         Stamp stamp);
/// The configuration of a state message; velocities are kept.
Configuration configuration_from_lcm(const workspace_state_t& state);
/// The shapes of a state message's structures (as its sender inferred them). Throws
/// std::invalid_argument for a structure with two cubes in one cell or cells not face to face.
PolyominoMultiset shapes_from_lcm(const workspace_state_t& state);

goal_t to_lcm(const Target& target, Stamp stamp);
Target target_from_lcm(const goal_t& goal);

motion_t to_lcm(const Motion& motion);
/// Throws std::invalid_argument for an unknown motion kind.
Motion motion_from_lcm(const motion_t& motion);

}  // namespace mmc::lcm_bridge
