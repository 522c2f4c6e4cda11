// The device side: simulated R–L coils and the emulator's own watchdog, limit and sessions,
// driven packet by packet on simulated time (no terminal).

#include <cmath>

#include <gtest/gtest.h>

#include "coil_driver/coil_plant.hpp"
#include "coil_driver/faults.hpp"
#include "coil_driver/firmware_emulator.hpp"

namespace mmc::coil {
namespace {

// A host stand-in: sends packets to the emulator, collects what comes back.
class FakeHost {
 public:
  explicit FakeHost(FirmwareEmulator& device) : device_(device) {}

  void send(protocol::Message message, double now) { send_as(seq_++, std::move(message), now); }
  void send_as(std::uint32_t seq, protocol::Message message, double now) {
    device_.receive(protocol::encode({seq, std::move(message)}), now);
  }
  void setpoint(const Vec3& amps, double now) {
    protocol::Setpoint s;
    for (int k = 0; k < kChannels; ++k) s.current_ua[k] = protocol::to_microamps(amps(k));
    send(s, now);
  }
  /// Advances the device in 1 ms steps from `from` to `to`, collecting its packets.
  double run(double from, double to) {
    for (double t = from; t < to - 1e-12;) {
      t = std::min(to, t + 1e-3);
      device_.advance(t);
      decoder_.feed(device_.take_output(), received_);
    }
    return to;
  }
  template <class T>
  std::vector<T> received() const {
    std::vector<T> out;
    for (const protocol::Packet& p : received_) {
      if (const T* m = std::get_if<T>(&p.message)) out.push_back(*m);
    }
    return out;
  }
  void forget() { received_.clear(); }

 private:
  FirmwareEmulator& device_;
  protocol::FrameDecoder decoder_;
  std::vector<protocol::Packet> received_;
  std::uint32_t seq_ = 0;
};

TEST(CoilPlant, LargeStepSlewsAtTheSupplyVoltage) {
  // 2 ohm, 10 mH on 24 V toward 5 A: the amplifier saturates, so i = 12·(1 − e^(−200 t)).
  CoilPlant plant({2.0, 0.01, 24.0, 1e-3});
  plant.advance(5.0, 1e-3);
  EXPECT_NEAR(plant.current(), 12.0 * (1.0 - std::exp(-0.2)), 1e-9);
  EXPECT_EQ(plant.voltage(), 24.0);
  plant.advance(5.0, 0.1);
  EXPECT_NEAR(plant.current(), 5.0, 1e-9);
  EXPECT_NEAR(plant.voltage(), 10.0, 1e-6);  // R·I at rest
}

TEST(CoilPlant, SmallStepFollowsAFirstOrderLag) {
  // Unsaturated: di/dt = (i_set − i)(R/L + 1/τc) = (i_set − i)·1200/s.
  CoilPlant plant({2.0, 0.01, 24.0, 1e-3});
  plant.advance(0.5, 1e-3);
  EXPECT_NEAR(plant.current(), 0.5 * (1.0 - std::exp(-1.2)), 1e-9);
}

TEST(FirmwareEmulator, FollowsSetPointsAndReportsTelemetry) {
  FirmwareEmulator device(default_emulator_settings(), 0.0);
  FakeHost host(device);
  host.send(protocol::VersionRequest{}, 0.0);
  host.setpoint(Vec3(2.0, -1.25, 0.5), 0.0);
  double now = host.run(0.0, 0.1);
  EXPECT_NEAR(device.currents().x(), 2.0, 1e-9);
  EXPECT_NEAR(device.currents().y(), -1.25, 1e-9);
  const auto versions = host.received<protocol::Version>();
  ASSERT_EQ(versions.size(), 1u);
  EXPECT_EQ(versions[0].protocol, protocol::kProtocolVersion);
  EXPECT_EQ(versions[0].firmware, "mmc-coil-emulator");
  const auto telemetry = host.received<protocol::Telemetry>();
  ASSERT_GE(telemetry.size(), 4u);  // every 20 ms
  EXPECT_NEAR(protocol::from_microamps(telemetry.back().current_ua[0]), 2.0, 1e-6);
  EXPECT_NEAR(protocol::from_microamps(telemetry.back().current_ua[1]), -1.25, 1e-6);
  EXPECT_EQ(telemetry.back().last_seq, 1u);
  EXPECT_EQ(telemetry.back().faults, 0u);
  EXPECT_NEAR(protocol::from_millicelsius(telemetry.back().temperature_mc[0]), 25.0, 0.01);
  host.setpoint(Vec3::Zero(), now);
  now = host.run(now, now + 0.1);
  EXPECT_NEAR(device.currents().norm(), 0.0, 1e-9);
}

TEST(FirmwareEmulator, OwnWatchdogZeroesTheCoilsAndLatchesUntilReset) {
  FirmwareEmulator device(default_emulator_settings(), 0.0);  // 0.5 s watchdog
  FakeHost host(device);
  host.setpoint(Vec3(3.0, 0.0, 0.0), 0.0);
  double now = host.run(0.0, 0.4);
  EXPECT_NEAR(device.currents().x(), 3.0, 1e-9);
  now = host.run(now, 0.7);  // silence past the timeout
  EXPECT_EQ(device.faults(), fault::kWatchdog);
  EXPECT_NEAR(device.currents().x(), 0.0, 1e-6);
  const auto reports = host.received<protocol::FaultReport>();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].faults, fault::kWatchdog);
  // Set-points are ignored while latched.
  host.setpoint(Vec3(1.0, 0.0, 0.0), now);
  now = host.run(now, now + 0.05);
  EXPECT_EQ(device.setpoints(), Vec3::Zero());
  // Reset: cleared, telemetry answers at once, and set-points are obeyed again.
  host.forget();
  host.send(protocol::Reset{}, now);
  EXPECT_EQ(device.faults(), 0u);
  now = host.run(now, now + 0.001);
  ASSERT_FALSE(host.received<protocol::Telemetry>().empty());
  EXPECT_EQ(host.received<protocol::Telemetry>().front().faults, 0u);
  host.setpoint(Vec3(1.0, 0.0, 0.0), now);
  host.run(now, now + 0.05);
  EXPECT_NEAR(device.currents().x(), 1.0, 1e-9);
}

TEST(FirmwareEmulator, SetPointBeyondTheDeviceLimitLatchesOvercurrent) {
  FirmwareEmulator device(default_emulator_settings(), 0.0);  // 5 A per channel
  FakeHost host(device);
  host.setpoint(Vec3(1.0, 0.0, 0.0), 0.0);
  double now = host.run(0.0, 0.05);
  host.setpoint(Vec3(1.0, 0.0, -5.000001), now);
  host.run(now, now + 0.05);
  EXPECT_EQ(device.faults(), fault::kOvercurrent);
  EXPECT_EQ(device.setpoints(), Vec3::Zero());
  EXPECT_NEAR(device.currents().x(), 0.0, 1e-6);
}

TEST(FirmwareEmulator, StaleSetPointsAreIgnoredUntilANewSession) {
  FirmwareEmulator device(default_emulator_settings(), 0.0);
  FakeHost host(device);
  protocol::Setpoint one{{1000000, 0, 0}};
  protocol::Setpoint two{{2000000, 0, 0}};
  host.send_as(10, one, 0.0);
  host.send_as(9, two, 0.0);   // older: ignored
  host.send_as(10, two, 0.0);  // repeated: ignored
  EXPECT_EQ(device.setpoints().x(), 1.0);
  EXPECT_EQ(device.last_seq(), 10u);
  // A restarted host opens a session and may count from 0 again.
  host.send_as(0, protocol::VersionRequest{}, 0.0);
  host.send_as(1, two, 0.0);
  EXPECT_EQ(device.setpoints().x(), 2.0);
  EXPECT_EQ(device.last_seq(), 1u);
}

TEST(FirmwareEmulator, HotCoilTripsAndStaysTrippedUntilCool) {
  EmulatorSettings settings = default_emulator_settings();
  settings.channels[1].thermal = {25.0, 0.5, 20.0, 60.0, 80.0};  // 4 A, 2 ohm: 32 W → 665 °C
  settings.watchdog_timeout = 100.0;
  FirmwareEmulator device(settings, 0.0);
  FakeHost host(device);
  host.setpoint(Vec3(0.0, 4.0, 0.0), 0.0);
  double now = host.run(0.0, 0.06);  // trips at about 45 ms
  EXPECT_EQ(device.faults(), fault::kOvertemp);
  EXPECT_EQ(device.setpoints(), Vec3::Zero());
  host.send(protocol::Reset{}, now);
  EXPECT_EQ(device.faults(), fault::kOvertemp);  // still hot
  now = host.run(now, now + 3.0);
  host.send(protocol::Reset{}, now);
  EXPECT_EQ(device.faults(), 0u);
}

}  // namespace
}  // namespace mmc::coil
