#include "coil_driver/firmware_link.hpp"

#include <variant>
#include <vector>

#include <fmt/format.h>

#include "coil_driver/serial_port.hpp"
#include "core/overloaded.hpp"

namespace mmc::coil {

FirmwareLink::FirmwareLink(LinkSettings settings) : settings_(std::move(settings)) {}

void FirmwareLink::try_open(double now) {
  next_attempt_ = now + settings_.reconnect_interval;
  auto opened = open_serial_port(settings_.device, settings_.baud);
  if (auto* why = std::get_if<std::string>(&opened)) {
    problem_ = *why;
    return;
  }
  port_ = std::move(std::get<ByteStream>(opened));
  decoder_.clear();
  rx_seq_.reset();
  state_ = State::kHandshake;
  last_heard_ = now;
  problem_ = settings_.device + ": waiting for the device's version";
  send(protocol::VersionRequest{});
}

LinkEvent FirmwareLink::drop(std::string why, double now) {
  const bool was_up = state_ == State::kUp;
  port_.close();
  state_ = State::kClosed;
  telemetry_.reset();
  problem_ = std::move(why);
  write_problem_.clear();
  next_attempt_ = now + settings_.reconnect_interval;
  if (!was_up) return LinkEvent::kNone;
  ++counters_.losses;
  return LinkEvent::kLost;
}

LinkEvent FirmwareLink::service(double now) {
  if (state_ == State::kClosed) {
    if (now < next_attempt_) return LinkEvent::kNone;
    try_open(now);
    if (state_ == State::kClosed) return LinkEvent::kNone;
  }
  if (!write_problem_.empty()) return drop(write_problem_, now);
  std::vector<std::uint8_t> bytes;
  if (port_.read_available(bytes) == StreamStatus::kGone) return drop(port_.error(), now);
  std::vector<protocol::Packet> packets;
  decoder_.feed(bytes, packets);
  counters_.bad_frames = decoder_.counters().bad_frames + decoder_.counters().overlong;
  const bool was_up = up();
  for (const protocol::Packet& p : packets) {
    last_heard_ = now;
    handle(p);
    if (state_ == State::kClosed) return LinkEvent::kNone;  // refused the device's version
  }
  if (now - last_heard_ > settings_.link_timeout) {
    return drop(fmt::format("{}: no answer from the device for {:.3g} s", settings_.device, now - last_heard_), now);
  }
  return !was_up && up() ? LinkEvent::kUp : LinkEvent::kNone;
}

void FirmwareLink::handle(const protocol::Packet& packet) {
  ++counters_.packets;
  if (rx_seq_) {
    const std::int64_t gap = protocol::sequence_gap(*rx_seq_, packet.seq);
    if (gap > 1) counters_.missed += static_cast<std::size_t>(gap - 1);
  }
  rx_seq_ = packet.seq;
  std::visit(Overloaded{
                 [&](const protocol::Version& v) {
                   version_ = v;
                   if (v.protocol != protocol::kProtocolVersion) {
                     port_.close();
                     state_ = State::kClosed;
                     problem_ = settings_.device + ": device speaks protocol version " +
                                std::to_string(v.protocol) + ", this host " +
                                std::to_string(protocol::kProtocolVersion);
                     return;
                   }
                   if (state_ == State::kHandshake) {
                     state_ = State::kUp;
                     problem_.clear();
                     ++counters_.connects;
                   }
                 },
                 [&](const protocol::Telemetry& t) {
                   if (state_ != State::kUp) return;
                   DeviceTelemetry d;
                   for (int k = 0; k < kChannels; ++k) {
                     d.current(k) = protocol::from_microamps(t.current_ua[k]);
                     d.temperature(k) = protocol::from_millicelsius(t.temperature_mc[k]);
                   }
                   d.faults = t.faults;
                   d.last_seq = t.last_seq;
                   telemetry_ = d;
                 },
                 [&](const protocol::FaultReport& f) {
                   if (telemetry_) telemetry_->faults = f.faults;
                 },
                 // Heartbeats only prove the line is alive; host-bound echoes are ignored.
                 [](const auto&) {},
             },
             packet.message);
}

void FirmwareLink::send(protocol::Message message) {
  const std::vector<std::uint8_t> frame = protocol::encode({tx_seq_++, std::move(message)});
  if (port_.write(frame) == StreamStatus::kGone) write_problem_ = port_.error();
}

void FirmwareLink::send_setpoint(const Vec3& current) {
  if (!up()) return;
  protocol::Setpoint s;
  for (int k = 0; k < kChannels; ++k) s.current_ua[k] = protocol::to_microamps(current(k));
  send(s);
  ++counters_.setpoints;
}

void FirmwareLink::send_reset() {
  if (up()) send(protocol::Reset{});
}

}  // namespace mmc::coil
