#include "coil_driver/protocol.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "coil_driver/cobs.hpp"
#include "coil_driver/crc16.hpp"

namespace mmc::coil::protocol {
namespace {

// Wire type codes: host → device below 0x80, device → host from 0x80 (Heartbeat goes both ways).
enum TypeCode : std::uint8_t {
  kSetpointCode = 0x01,
  kHeartbeatCode = 0x02,
  kResetCode = 0x03,
  kVersionRequestCode = 0x04,
  kTelemetryCode = 0x81,
  kFaultReportCode = 0x82,
  kVersionCode = 0x83,
};

constexpr std::size_t kHeaderBytes = 1 + 4;  // type, sequence number
constexpr std::size_t kCrcBytes = 2;

class ByteWriter {
 public:
  void u8(std::uint8_t v) { bytes_.push_back(v); }
  void u16(std::uint16_t v) { unsigned_le(v, 2); }
  void u32(std::uint32_t v) { unsigned_le(v, 4); }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void i32x3(const std::array<std::int32_t, 3>& v) {
    for (const std::int32_t x : v) i32(x);
  }
  std::vector<std::uint8_t>& bytes() { return bytes_; }

 private:
  void unsigned_le(std::uint32_t v, int n) {
    for (int i = 0; i < n; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::vector<std::uint8_t> bytes_;
};

// Reads a body; every read past the end marks the body bad instead of reading garbage.
class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(unsigned_le(1)); }
  std::uint16_t u16() { return static_cast<std::uint16_t>(unsigned_le(2)); }
  std::uint32_t u32() { return unsigned_le(4); }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  std::array<std::int32_t, 3> i32x3() { return {i32(), i32(), i32()}; }
  std::string text(std::size_t n) {
    if (!take(n)) return {};
    return std::string(bytes_.begin() + static_cast<std::ptrdiff_t>(at_ - n),
                       bytes_.begin() + static_cast<std::ptrdiff_t>(at_));
  }
  /// True when every read fit and the whole body was read.
  bool complete() const { return ok_ && at_ == bytes_.size(); }

 private:
  bool take(std::size_t n) {
    if (!ok_ || bytes_.size() - at_ < n) {
      ok_ = false;
      return false;
    }
    at_ += n;
    return true;
  }
  std::uint32_t unsigned_le(int n) {
    if (!take(static_cast<std::size_t>(n))) return 0;
    std::uint32_t v = 0;
    for (int i = 0; i < n; ++i) v |= static_cast<std::uint32_t>(bytes_[at_ - n + i]) << (8 * i);
    return v;
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
  bool ok_ = true;
};

std::uint8_t write_body(ByteWriter& w, const Setpoint& m) {
  w.i32x3(m.current_ua);
  return kSetpointCode;
}
std::uint8_t write_body(ByteWriter&, const Heartbeat&) { return kHeartbeatCode; }
std::uint8_t write_body(ByteWriter&, const Reset&) { return kResetCode; }
std::uint8_t write_body(ByteWriter&, const VersionRequest&) { return kVersionRequestCode; }
std::uint8_t write_body(ByteWriter& w, const Telemetry& m) {
  w.i32x3(m.current_ua);
  w.i32x3(m.temperature_mc);
  w.u16(m.faults);
  w.u32(m.last_seq);
  return kTelemetryCode;
}
std::uint8_t write_body(ByteWriter& w, const FaultReport& m) {
  w.u16(m.faults);
  return kFaultReportCode;
}
std::uint8_t write_body(ByteWriter& w, const Version& m) {
  const std::size_t n = std::min(m.firmware.size(), kMaxFirmwareName);
  w.u8(m.protocol);
  w.u8(static_cast<std::uint8_t>(n));
  for (std::size_t i = 0; i < n; ++i) w.u8(static_cast<std::uint8_t>(m.firmware[i]));
  return kVersionCode;
}

std::optional<Message> read_body(std::uint8_t type, ByteReader& r) {
  std::optional<Message> m;
  switch (type) {
    case kSetpointCode: m = Setpoint{r.i32x3()}; break;
    case kHeartbeatCode: m = Heartbeat{}; break;
    case kResetCode: m = Reset{}; break;
    case kVersionRequestCode: m = VersionRequest{}; break;
    case kTelemetryCode: {
      Telemetry t;
      t.current_ua = r.i32x3();
      t.temperature_mc = r.i32x3();
      t.faults = r.u16();
      t.last_seq = r.u32();
      m = t;
      break;
    }
    case kFaultReportCode: m = FaultReport{r.u16()}; break;
    case kVersionCode: {
      Version v;
      v.protocol = r.u8();
      const std::size_t n = r.u8();
      if (n > kMaxFirmwareName) return std::nullopt;
      v.firmware = r.text(n);
      m = v;
      break;
    }
    default: return std::nullopt;
  }
  if (!r.complete()) return std::nullopt;
  return m;
}

}  // namespace

std::vector<std::uint8_t> encode(const Packet& packet) {
  ByteWriter w;
  w.u8(0);  // the type, known once the body is written
  w.u32(packet.seq);
  const std::uint8_t type = std::visit([&w](const auto& m) { return write_body(w, m); }, packet.message);
  w.bytes()[0] = type;
  w.u16(crc16_ccitt(w.bytes()));
  std::vector<std::uint8_t> frame = cobs_encode(w.bytes());
  frame.insert(frame.begin(), 0);
  frame.push_back(0);
  return frame;
}

std::optional<Packet> decode_frame(std::span<const std::uint8_t> stuffed) {
  const auto raw = cobs_decode(stuffed);
  if (!raw || raw->size() < kHeaderBytes + kCrcBytes) return std::nullopt;
  const std::span<const std::uint8_t> bytes(*raw);
  const std::span<const std::uint8_t> covered = bytes.first(bytes.size() - kCrcBytes);
  ByteReader crc_reader(bytes.last(kCrcBytes));
  if (crc_reader.u16() != crc16_ccitt(covered)) return std::nullopt;
  ByteReader header(covered.first(kHeaderBytes));
  const std::uint8_t type = header.u8();
  const std::uint32_t seq = header.u32();
  ByteReader body(covered.subspan(kHeaderBytes));
  std::optional<Message> message = read_body(type, body);
  if (!message) return std::nullopt;
  return Packet{seq, std::move(*message)};
}

void FrameDecoder::feed(std::span<const std::uint8_t> bytes, std::vector<Packet>& out) {
  for (const std::uint8_t byte : bytes) {
    if (byte != 0) {
      if (frame_.size() < kMaxStuffedFrame) {
        frame_.push_back(byte);
      } else if (!overlong_) {
        overlong_ = true;
        ++counters_.overlong;
      }
      continue;
    }
    // A delimiter: the bytes since the last one are a frame (or idle line, when none).
    if (!frame_.empty() && !overlong_) {
      if (auto packet = decode_frame(frame_)) {
        ++counters_.packets;
        out.push_back(std::move(*packet));
      } else {
        ++counters_.bad_frames;
      }
    }
    clear();
  }
}

void FrameDecoder::clear() {
  frame_.clear();
  overlong_ = false;
}

std::int64_t sequence_gap(std::uint32_t from, std::uint32_t to) {
  return static_cast<std::int32_t>(to - from);
}

namespace {

std::int32_t to_int32(double v) {
  if (!std::isfinite(v)) return 0;
  constexpr double lo = std::numeric_limits<std::int32_t>::min();
  constexpr double hi = std::numeric_limits<std::int32_t>::max();
  return static_cast<std::int32_t>(std::clamp(v, lo, hi));
}

}  // namespace

std::int32_t to_microamps(double amperes) {
  std::int32_t n = to_int32(std::trunc(amperes * 1e6));
  // The product may round up to the next integer; step back so the result never grows.
  if (std::abs(from_microamps(n)) > std::abs(amperes)) n += n > 0 ? -1 : 1;
  return n;
}
double from_microamps(std::int32_t microamps) { return microamps / 1e6; }
std::int32_t to_millicelsius(double celsius) { return to_int32(std::round(celsius * 1e3)); }
double from_millicelsius(std::int32_t millicelsius) { return millicelsius / 1e3; }

}  // namespace mmc::coil::protocol
