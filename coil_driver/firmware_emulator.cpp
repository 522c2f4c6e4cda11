#include "coil_driver/firmware_emulator.hpp"

#include <algorithm>
#include <cstdlib>
#include <utility>

#include "coil_driver/faults.hpp"
#include "core/overloaded.hpp"

namespace mmc::coil {
namespace {

CoilPlant make_plant(const EmulatorSettings& s, int k) {
  CoilPlantParams p;
  p.resistance = s.channels[k].resistance;
  p.inductance = s.channels[k].inductance;
  p.supply_voltage = s.supply_voltage;
  return CoilPlant(p);
}

}  // namespace

EmulatorSettings default_emulator_settings() {
  EmulatorSettings s;
  for (EmulatedChannel& c : s.channels) {
    c.resistance = 2.0;
    c.inductance = 0.01;
    c.max_current = 5.0;
    c.thermal = ThermalParams{25.0, 300.0, 1.0, 60.0, 80.0};
  }
  s.supply_voltage = 24.0;
  s.watchdog_timeout = 0.5;
  s.telemetry_period = 0.02;
  return s;
}

FirmwareEmulator::FirmwareEmulator(EmulatorSettings settings, double now)
    : settings_(std::move(settings)),
      plants_{make_plant(settings_, 0), make_plant(settings_, 1), make_plant(settings_, 2)},
      thermal_{ThermalModel(settings_.channels[0].thermal), ThermalModel(settings_.channels[1].thermal),
               ThermalModel(settings_.channels[2].thermal)},
      watchdog_(settings_.watchdog_timeout),
      last_time_(now),
      next_telemetry_(now) {}

Vec3 FirmwareEmulator::currents() const {
  return {plants_[0].current(), plants_[1].current(), plants_[2].current()};
}

Vec3 FirmwareEmulator::temperatures() const {
  return {thermal_[0].temperature(), thermal_[1].temperature(), thermal_[2].temperature()};
}

void FirmwareEmulator::receive(std::span<const std::uint8_t> bytes, double now) {
  std::vector<protocol::Packet> packets;
  decoder_.feed(bytes, packets);
  for (const protocol::Packet& p : packets) handle(p, now);
}

void FirmwareEmulator::handle(const protocol::Packet& packet, double now) {
  std::visit(Overloaded{
                 [&](const protocol::Setpoint& s) { accept_setpoint(packet.seq, s, now); },
                 [&](const protocol::Heartbeat&) { send(protocol::Heartbeat{}); },
                 [&](const protocol::Reset&) {
                   bool cooled = true;
                   for (const ThermalModel& t : thermal_) cooled = cooled && t.cooled();
                   faults_ = cooled ? 0 : fault::kOvertemp;
                   watchdog_.reset();
                   send(telemetry());
                 },
                 [&](const protocol::VersionRequest&) {
                   session_has_seq_ = false;
                   send(protocol::Version{protocol::kProtocolVersion, settings_.firmware});
                 },
                 // Device-to-host messages coming back (an echoing line) are ignored.
                 [](const auto&) {},
             },
             packet.message);
}

void FirmwareEmulator::accept_setpoint(std::uint32_t seq, const protocol::Setpoint& setpoint,
                                       double now) {
  if (session_has_seq_ && protocol::sequence_gap(last_seq_, seq) <= 0) return;  // stale or repeated
  session_has_seq_ = true;
  last_seq_ = seq;
  watchdog_.feed(now);
  if (faults_ & fault::kLatching) return;
  Vec3 wanted;
  for (int k = 0; k < kChannels; ++k) {
    wanted(k) = protocol::from_microamps(setpoint.current_ua[k]);
    if (std::abs(wanted(k)) > settings_.channels[k].max_current) {
      latch(fault::kOvercurrent);
      return;
    }
  }
  setpoint_ = wanted;
}

void FirmwareEmulator::latch(std::uint32_t faults) {
  const std::uint32_t fresh = faults & ~faults_;
  if (fresh == 0) return;
  faults_ |= fresh;
  setpoint_ = Vec3::Zero();
  send(protocol::FaultReport{static_cast<std::uint16_t>(faults_)});
}

void FirmwareEmulator::advance(double now) {
  const double dt = now - last_time_;
  if (dt > 0.0) {
    last_time_ = now;
    for (int k = 0; k < kChannels; ++k) {
      plants_[k].advance(setpoint_(k), dt);
      thermal_[k].advance(plants_[k].current(), settings_.channels[k].resistance, dt);
      if (thermal_[k].tripped()) latch(fault::kOvertemp);
    }
  }
  if (watchdog_.check(now)) latch(fault::kWatchdog);
  if (now >= next_telemetry_) {
    send(telemetry());
    next_telemetry_ = std::max(next_telemetry_ + settings_.telemetry_period, now);
  }
}

protocol::Telemetry FirmwareEmulator::telemetry() const {
  protocol::Telemetry t;
  const Vec3 i = currents();
  const Vec3 temp = temperatures();
  for (int k = 0; k < kChannels; ++k) {
    t.current_ua[k] = protocol::to_microamps(i(k));
    t.temperature_mc[k] = protocol::to_millicelsius(temp(k));
  }
  t.faults = static_cast<std::uint16_t>(faults_);
  t.last_seq = last_seq_;
  return t;
}

void FirmwareEmulator::send(protocol::Message message) {
  const std::vector<std::uint8_t> frame = protocol::encode({tx_seq_++, std::move(message)});
  output_.insert(output_.end(), frame.begin(), frame.end());
}

std::vector<std::uint8_t> FirmwareEmulator::take_output() { return std::exchange(output_, {}); }

}  // namespace mmc::coil
