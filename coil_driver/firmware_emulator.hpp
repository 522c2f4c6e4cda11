#pragma once
// The device side of the firmware protocol (protocol.hpp), emulated: what the amplifier
// firmware of a real coil system does, with a simulated R–L coil per channel (coil_plant.hpp)
// and a temperature model per coil (thermal_model.hpp). The host is tested against it, and a
// lab can develop against it without hardware.
//
// Like real firmware it trusts nothing the host says:
//   * its own watchdog: no set-point for watchdog_timeout → every set-point to zero (the coils
//     then run down as fast as the supply allows) and fault::kWatchdog latched;
//   * its own current limit: a set-point beyond a channel's max_current latches
//     fault::kOvercurrent and zeroes the set-points instead of being obeyed;
//   * its own temperature trip: fault::kOvertemp;
//   * while any fault is latched set-points are ignored; Reset clears the faults whose cause
//     is gone (a hot coil stays tripped until it cooled below its derate temperature).
// Each newly latched fault is announced with a FaultReport; Telemetry goes out every
// telemetry_period.
//
// Plain logic on explicit time: bytes in, bytes out; pty_emulator.hpp puts it on a terminal.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "coil_driver/channels.hpp"
#include "coil_driver/coil_plant.hpp"
#include "coil_driver/protocol.hpp"
#include "coil_driver/thermal_model.hpp"
#include "coil_driver/watchdog.hpp"

namespace mmc::coil {

struct EmulatedChannel {
  double resistance = 0.0;   // Ω
  double inductance = 0.0;   // H
  double max_current = 0.0;  // A, the device's own limit
  ThermalParams thermal;
};

struct EmulatorSettings {
  std::array<EmulatedChannel, kChannels> channels;
  double supply_voltage = 0.0;    // V
  double watchdog_timeout = 0.0;  // s
  double telemetry_period = 0.0;  // s
  std::string firmware = "mmc-coil-emulator";
};

/// The emulator of `mmc coil-emulator` without a configuration: three 2 Ω, 10 mH coils limited
/// to 5 A on a 24 V supply, thermal time constant 300 s at 1 K/W from 25 °C (derate 60 °C,
/// trip 80 °C); watchdog 0.5 s; telemetry every 20 ms.
EmulatorSettings default_emulator_settings();

class FirmwareEmulator {
 public:
  FirmwareEmulator(EmulatorSettings settings, double now);

  /// Bytes from the host, arrived at `now`.
  void receive(std::span<const std::uint8_t> bytes, double now);
  /// Simulates the coils up to `now`; queues the telemetry and fault reports that are due.
  void advance(double now);
  /// The bytes queued for the host since the last call.
  std::vector<std::uint8_t> take_output();

  Vec3 currents() const;
  Vec3 setpoints() const { return setpoint_; }
  Vec3 temperatures() const;
  std::uint32_t faults() const { return faults_; }
  /// The sequence number of the last set-point accepted.
  std::uint32_t last_seq() const { return last_seq_; }
  const protocol::DecoderCounters& decoder_counters() const { return decoder_.counters(); }

 private:
  void handle(const protocol::Packet& packet, double now);
  void accept_setpoint(std::uint32_t seq, const protocol::Setpoint& setpoint, double now);
  void latch(std::uint32_t faults);
  void send(protocol::Message message);
  protocol::Telemetry telemetry() const;

  EmulatorSettings settings_;
  std::array<CoilPlant, kChannels> plants_;
  std::array<ThermalModel, kChannels> thermal_;
  Watchdog watchdog_;
  protocol::FrameDecoder decoder_;
  Vec3 setpoint_ = Vec3::Zero();
  std::uint32_t faults_ = 0;
  std::uint32_t last_seq_ = 0;
  bool session_has_seq_ = false;
  std::uint32_t tx_seq_ = 0;
  double last_time_;
  double next_telemetry_;
  std::vector<std::uint8_t> output_;
};

}  // namespace mmc::coil
