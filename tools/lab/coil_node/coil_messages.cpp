#include "tools/lab/coil_node/coil_messages.hpp"

#include <mmc/coil_status_t.hpp>

#include "coil_driver/faults.hpp"

namespace mmc::coil_node {

// The library's fault bits are the message's.
static_assert(coil::fault::kWatchdog == coil_status_t::FAULT_WATCHDOG);
static_assert(coil::fault::kOvertemp == coil_status_t::FAULT_OVERTEMP);
static_assert(coil::fault::kOvercurrent == coil_status_t::FAULT_OVERCURRENT);
static_assert(coil::fault::kLink == coil_status_t::FAULT_LINK);
static_assert(coil::fault::kDerated == coil_status_t::FAULT_DERATED);
static_assert(coil::fault::kSaturated == coil_status_t::FAULT_SATURATED);
static_assert(coil::fault::kRejected == coil_status_t::FAULT_REJECTED);

std::variant<coil::FieldCommand, std::string> field_command_from_lcm(const field_cmd_t& message) {
  coil::FieldCommand c;
  c.azimuth = message.azimuth;
  c.magnitude = message.magnitude;
  c.elevation_angle = message.elevation_angle;
  switch (message.elevation) {
    case field_cmd_t::ELEVATION_NEUTRAL: c.elevation = coil::ElevationMode::kNeutral; break;
    case field_cmd_t::ELEVATION_SOUTH_UP: c.elevation = coil::ElevationMode::kSouthUp; break;
    case field_cmd_t::ELEVATION_NORTH_UP: c.elevation = coil::ElevationMode::kNorthUp; break;
    case field_cmd_t::ELEVATION_EXPLICIT: c.elevation = coil::ElevationMode::kExplicit; break;
    default: return "unknown elevation code " + std::to_string(message.elevation);
  }
  return c;
}

coil_cmd_t to_lcm(const coil::CoilOutput& output, std::int64_t field_cmd_seq, double field_cmd_lab_time,
                  lcm_bridge::Stamp stamp) {
  coil_cmd_t m;
  m.utime = stamp.utime;
  m.seq = stamp.seq;
  m.field_cmd_seq = field_cmd_seq;
  m.field_cmd_lab_time = field_cmd_lab_time;
  for (int k = 0; k < coil::kChannels; ++k) {
    m.current[k] = output.current(k);
    m.field[k] = output.field(k);
  }
  m.saturated = output.saturated();
  m.scale = output.scale;
  return m;
}

}  // namespace mmc::coil_node
