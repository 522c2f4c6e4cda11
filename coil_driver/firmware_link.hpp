#pragma once
// The host side of the firmware protocol (protocol.hpp) on a serial device.
//
// The link opens the device, handshakes (VersionRequest → Version with the same protocol
// version) and is then up: set-points go out, telemetry comes in. It is lost when the device
// disappears (end of file, EIO, hang-up — a pulled USB cable, a closed emulator) or stays
// silent for link_timeout; then it closes the device and tries to open it again every
// reconnect_interval, handshaking anew. service() reports each transition once, so the driver
// can latch the loss. Everything runs on the caller's thread on explicit time.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "coil_driver/byte_stream.hpp"
#include "coil_driver/channels.hpp"
#include "coil_driver/protocol.hpp"

namespace mmc::coil {

struct LinkSettings {
  std::string device;               // e.g. /dev/ttyACM0
  int baud = 115200;
  double reconnect_interval = 0.5;  // s between attempts to open the device
  double link_timeout = 0.5;        // s without a valid packet before the device counts as lost
};

struct DeviceTelemetry {
  Vec3 current = Vec3::Zero();      // A, measured
  Vec3 temperature = Vec3::Zero();  // °C
  std::uint32_t faults = 0;         // fault:: bits latched in the device
  std::uint32_t last_seq = 0;       // the last set-point sequence number the device accepted
};

struct LinkCounters {
  std::size_t connects = 0;      // handshakes completed
  std::size_t losses = 0;        // times an up link was lost
  std::size_t packets = 0;       // valid packets received
  std::size_t bad_frames = 0;    // frames dropped by the decoder
  std::size_t missed = 0;        // packets the device sent that never arrived (sequence gaps)
  std::size_t setpoints = 0;     // set-points written
};

enum class LinkEvent { kNone, kUp, kLost };

class FirmwareLink {
 public:
  explicit FirmwareLink(LinkSettings settings);

  /// Opens, reads, decodes and times out as due at `now`; returns the transition, if any.
  LinkEvent service(double now);
  bool up() const { return state_ == State::kUp; }

  /// Sends a set-point (quantised toward zero); ignored unless up.
  void send_setpoint(const Vec3& current);
  /// Asks the device to clear its latched faults; ignored unless up.
  void send_reset();

  /// The latest telemetry of this connection (none before the first, and after a loss).
  const std::optional<DeviceTelemetry>& telemetry() const { return telemetry_; }
  const std::optional<protocol::Version>& version() const { return version_; }
  const LinkCounters& counters() const { return counters_; }
  /// Why the link is not up (empty while it is).
  const std::string& problem() const { return problem_; }

 private:
  enum class State { kClosed, kHandshake, kUp };
  void try_open(double now);
  LinkEvent drop(std::string why, double now);
  void handle(const protocol::Packet& packet);
  void send(protocol::Message message);

  LinkSettings settings_;
  State state_ = State::kClosed;
  ByteStream port_;
  protocol::FrameDecoder decoder_;
  double next_attempt_ = -1e300;
  double last_heard_ = 0.0;
  std::uint32_t tx_seq_ = 0;
  std::optional<std::uint32_t> rx_seq_;
  std::optional<DeviceTelemetry> telemetry_;
  std::optional<protocol::Version> version_;
  std::string problem_ = "not connected yet";
  std::string write_problem_;
  LinkCounters counters_;
};

}  // namespace mmc::coil
