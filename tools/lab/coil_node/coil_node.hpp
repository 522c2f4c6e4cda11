#pragma once
// The coil driver as an LCM node (`mmc coil-driver`).
//
// Subscribes MMC_FIELD_CMD (field_cmd_t) and MMC_COIL_RESET (coil_reset_t); every tick_period
// steps the controller (coil_driver/coil_controller.hpp), exchanges with the backend and
// publishes the set-points on MMC_COIL_CMD (coil_cmd_t); every status_period publishes
// MMC_COIL_STATUS (coil_status_t) with what the device measured; heartbeats as "coil-driver".
//
// On SIGINT or SIGTERM it stops taking commands, ramps the currents to zero at the rate limit,
// waits until the device reports them below zero_current_tolerance (at most shutdown_timeout)
// and exits 0 — or 1 when a device that was reached never confirmed zero (its own watchdog
// then takes over).
// Further signals during the ramp are ignored: the ramp always completes.
//
// With a key, field commands and resets are applied only when authenticated and fresh
// (tools/lab/lcm_bridge/message_auth.hpp); others are refused and counted in commands_rejected.

#include <optional>
#include <ostream>
#include <string>

#include "coil_driver/coil_config.hpp"
#include "tools/lab/lcm_bridge/message_auth.hpp"

namespace mmc::coil_node {

/// Runs until stopped; `log` gets one line per event (link up or lost, faults, refusals).
/// Throws UserError when the LCM URL or the backend cannot be opened.
int run_coil_node(const coil::CoilDriverConfig& config, const std::string& lcm_url, std::ostream& log,
                  std::optional<lcm_bridge::AuthKey> key = std::nullopt);

}  // namespace mmc::coil_node
