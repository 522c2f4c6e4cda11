#pragma once
// The coil driver's configuration file (coils.json; an example is in tools/examples/coils/).
//
//   {
//     "field_model": {"helmholtz": [{"turns": N, "radius": R_m} × 3], "offset": [x, y, z]}
//                  | {"matrix": [[..] × 3], "offset": [..]}             (calibration_file.hpp)
//                  | {"calibration": "calibration.json"},   relative to the configuration
//     "coils": [{"resistance": Ω, "inductance": H, "max_current": A,
//                "max_rate": A/s (optional, only to be stricter than the supply allows),
//                "thermal": {"ambient": °C, "time_constant": s, "thermal_resistance": K/W,
//                            "derate_temperature": °C, "trip_temperature": °C}} × 3 (x, y, z)],
//     "supply_voltage": V,          the amplifiers' supply: the rate limit is
//                                   (V − R·I_max)/L per channel, the slowest the coil allows
//     "max_power": W,               Σ R·I² over the three coils
//     "max_field": T,               larger field commands are refused
//     "pivot_elevation": rad,       tilt of south-up / north-up (field_command.hpp)
//     "watchdog_timeout": s,        no field command this long → ramp down, latch
//     "tick_period": s,             control period; one step never ramps more than two
//     "status_period": s,           MMC_COIL_STATUS period
//     "shutdown_timeout": s,        how long a stop waits for measured currents to reach zero
//     "zero_current_tolerance": A,  what counts as zero then
//     "backend": {"kind": "sim"}
//              | {"kind": "emulator", "reconnect_interval": s, "link_timeout": s}
//              | {"kind": "serial", "device": "/dev/ttyACM0", "baud": 115200,
//                 "reconnect_interval": s, "link_timeout": s},
//     "emulator": {"watchdog_timeout": s, "telemetry_period": s}        (optional)
//   }
//
// Link timings default to reconnect_interval 0.5 s and link_timeout 0.5 s, baud to 115200;
// "emulator" defaults to default_emulator_settings()'s watchdog and telemetry period. The
// emulator (backend "emulator" and `mmc coil-emulator --config`) simulates the coils given
// here, with each coil's max_current as the device's own limit. Every other key is required;
// errors name the file and JSON path.

#include <filesystem>

#include "coil_driver/coil_controller.hpp"
#include "coil_driver/field_model.hpp"
#include "coil_driver/firmware_emulator.hpp"
#include "coil_driver/firmware_link.hpp"

namespace mmc::coil {

enum class BackendKind { kSerial, kEmulator, kSim };

struct BackendConfig {
  BackendKind kind = BackendKind::kSim;
  LinkSettings link;  // serial and emulator; for the emulator the device is its terminal
};

struct CoilDriverConfig {
  FieldModel model;
  ControllerSettings controller;
  BackendConfig backend;
  EmulatorSettings emulator;
  double tick_period = 0.0;
  double status_period = 0.0;
  double shutdown_timeout = 0.0;
  double zero_current_tolerance = 0.0;
};

CoilDriverConfig read_coil_driver_config(const std::filesystem::path& path);

}  // namespace mmc::coil
