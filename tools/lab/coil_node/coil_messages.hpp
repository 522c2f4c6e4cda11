#pragma once
// Conversions between the coil driver's LCM messages and the coil_driver library types.

#include <cstdint>
#include <string>
#include <variant>

#include <mmc/coil_cmd_t.hpp>
#include <mmc/field_cmd_t.hpp>

#include "coil_driver/coil_controller.hpp"
#include "coil_driver/field_command.hpp"
#include "tools/lab/lcm_bridge/convert.hpp"

namespace mmc::coil_node {

/// The field command of a message, or why it cannot be one (an unknown elevation code). Range
/// checks are the controller's.
std::variant<coil::FieldCommand, std::string> field_command_from_lcm(const field_cmd_t& message);

/// The set-point message of a controller output answering field command `field_cmd_seq`.
coil_cmd_t to_lcm(const coil::CoilOutput& output, std::int64_t field_cmd_seq, double field_cmd_lab_time,
                  lcm_bridge::Stamp stamp);

}  // namespace mmc::coil_node
