#pragma once
// The firmware protocol between the host and the coil amplifier, over a serial line.
//
// A packet is   type (1 byte) · sequence number (u32) · body · CRC-16 (u16)
// with integers little-endian and the CRC (crc16.hpp) over everything before it. The packet
// is COBS-stuffed (cobs.hpp) and sent between zero bytes — one before and one after, so that
// noise on an idle line is flushed as a bad frame of its own instead of spoiling the next.
// Each side numbers its packets 0, 1, 2, ... (wrapping at 2³²); the receiver counts gaps.
//
// Host → device: Setpoint, Heartbeat, Reset, VersionRequest.
// Device → host: Telemetry (periodic), FaultReport (when a fault latches), Version, Heartbeat.
// A VersionRequest opens a session: the device answers with Version and forgets the last
// sequence number it saw, so a restarted host can start again from 0. Within a session the
// device ignores set-points whose number is not newer than the last one.
//
// Currents travel as integer microamperes, rounded toward zero so that a quantised set-point
// is never larger than the one the host checked; temperatures as milli-degrees Celsius.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace mmc::coil::protocol {

inline constexpr std::uint8_t kProtocolVersion = 1;
inline constexpr std::size_t kMaxFirmwareName = 32;
/// The longest stuffed frame a decoder accepts; anything longer is noise.
inline constexpr std::size_t kMaxStuffedFrame = 64;

struct Setpoint {
  std::array<std::int32_t, 3> current_ua{};  // µA per channel
  bool operator==(const Setpoint&) const = default;
};
struct Heartbeat {
  bool operator==(const Heartbeat&) const = default;
};
/// Clears the device's latched faults whose cause is gone.
struct Reset {
  bool operator==(const Reset&) const = default;
};
struct VersionRequest {
  bool operator==(const VersionRequest&) const = default;
};
struct Telemetry {
  std::array<std::int32_t, 3> current_ua{};      // measured, µA
  std::array<std::int32_t, 3> temperature_mc{};  // coil temperatures, m°C
  std::uint16_t faults = 0;                      // fault:: bits
  std::uint32_t last_seq = 0;                    // the last host sequence number accepted
  bool operator==(const Telemetry&) const = default;
};
struct FaultReport {
  std::uint16_t faults = 0;  // every fault latched now
  bool operator==(const FaultReport&) const = default;
};
struct Version {
  std::uint8_t protocol = kProtocolVersion;
  std::string firmware;  // at most kMaxFirmwareName bytes
  bool operator==(const Version&) const = default;
};

using Message =
    std::variant<Setpoint, Heartbeat, Reset, VersionRequest, Telemetry, FaultReport, Version>;

struct Packet {
  std::uint32_t seq = 0;
  Message message;
  bool operator==(const Packet&) const = default;
};

/// The whole frame on the wire, delimiters included. A firmware name longer than
/// kMaxFirmwareName is cut.
std::vector<std::uint8_t> encode(const Packet& packet);

/// One stuffed frame (without its zero delimiters) back into a packet; nullopt when it is not
/// valid COBS, fails the CRC, has an unknown type or a body of the wrong length.
std::optional<Packet> decode_frame(std::span<const std::uint8_t> stuffed);

struct DecoderCounters {
  std::size_t packets = 0;     // valid packets delivered
  std::size_t bad_frames = 0;  // frames dropped: COBS, CRC, type or length
  std::size_t overlong = 0;    // runs longer than kMaxStuffedFrame dropped unread
  bool operator==(const DecoderCounters&) const = default;
};

/// Cuts a byte stream into frames and decodes them. Memory stays bounded whatever arrives:
/// an overlong run is dropped up to the next delimiter.
class FrameDecoder {
 public:
  /// Appends every valid packet completed by `bytes` to `out`.
  void feed(std::span<const std::uint8_t> bytes, std::vector<Packet>& out);
  const DecoderCounters& counters() const { return counters_; }
  /// Forgets a partial frame (after the line was reopened).
  void clear();

 private:
  std::vector<std::uint8_t> frame_;
  bool overlong_ = false;
  DecoderCounters counters_;
};

/// How far sequence number `to` is ahead of `from`, in serial-number arithmetic: 1 for the
/// next packet, ≤ 0 for a repeated or older one.
std::int64_t sequence_gap(std::uint32_t from, std::uint32_t to);

/// Amperes to wire microamperes, rounded toward zero and clamped to the int32 range; a
/// non-finite value becomes 0.
std::int32_t to_microamps(double amperes);
double from_microamps(std::int32_t microamps);
/// Degrees Celsius to wire milli-degrees, rounded to nearest and clamped; non-finite → 0.
std::int32_t to_millicelsius(double celsius);
double from_millicelsius(std::int32_t millicelsius);

}  // namespace mmc::coil::protocol
