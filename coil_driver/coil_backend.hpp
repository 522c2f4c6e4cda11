#pragma once
// Where the set-points go: the backends of the coil driver.
//
//   sim       no hardware: the set-points are the currents (the simulator reads MMC_COIL_CMD);
//   serial    the firmware link (firmware_link.hpp) on a serial device;
//   emulator  the firmware emulator on a pseudo-terminal in this process, behind the same
//             firmware link — the whole protocol path, without hardware.
//
// The driver calls exchange() once a control step: it services the link and sends the
// set-point when the link is up. Readings come from the device, never from the set-point,
// except in "sim", which has no device.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "coil_driver/channels.hpp"
#include "coil_driver/coil_config.hpp"

namespace mmc::coil {

struct BackendReading {
  bool link_ok = false;
  bool lost = false;                       // the link went down during this exchange
  std::optional<Vec3> current;             // A, measured (sim: the set-point)
  std::optional<Vec3> temperature;         // °C, measured by the device
  std::uint32_t device_faults = 0;         // fault:: bits latched in the device
  std::int64_t last_seq_seen = -1;         // the last set-point the device accepted (−1: none)
  std::string problem;                     // why the link is not ok
};

class CoilBackend {
 public:
  virtual ~CoilBackend() = default;
  virtual std::string_view name() const = 0;
  /// Services the device at `now` and sends `setpoint` (A) to it.
  virtual BackendReading exchange(const Vec3& setpoint, double now) = 0;
  /// Asks the device to clear its latched faults.
  virtual void reset_faults() = 0;
};

/// The backend of `config` (opening the emulator's terminal for "emulator"). Devices connect
/// on the first exchanges, not here.
std::unique_ptr<CoilBackend> make_backend(const CoilDriverConfig& config, double now);

}  // namespace mmc::coil
