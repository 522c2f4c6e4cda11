#pragma once
// Fault bits of the coil system, shared by the host controller, the firmware protocol and the
// status messages (they equal the FAULT_* constants of lcm_types/coil_status_t.lcm).
//
// Latching faults stop the coils — currents ramp to zero — and stay until an explicit reset;
// the others describe the moment and clear by themselves.

#include <cstdint>
#include <string>

namespace mmc::coil::fault {

inline constexpr std::uint32_t kWatchdog = 1;     // latching: commands stopped arriving
inline constexpr std::uint32_t kOvertemp = 2;     // latching: a coil reached its trip temperature
inline constexpr std::uint32_t kOvercurrent = 4;  // latching: a set-point beyond the device limit
inline constexpr std::uint32_t kLink = 8;         // latching on loss; momentary before first contact
inline constexpr std::uint32_t kDerated = 16;     // a coil is hot and its current limit reduced
inline constexpr std::uint32_t kSaturated = 32;   // the request was scaled down to fit the limits
inline constexpr std::uint32_t kRejected = 64;    // the latest field command was refused

inline constexpr std::uint32_t kLatching = kWatchdog | kOvertemp | kOvercurrent | kLink;

/// "watchdog, overtemp" (or "none").
std::string describe(std::uint32_t faults);

}  // namespace mmc::coil::fault
