// Host ↔ emulator end to end over a pseudo-terminal: set-points, telemetry, a pulled device
// and the reconnection.

#include <memory>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "coil_driver/coil_backend.hpp"
#include "coil_driver/coil_config.hpp"
#include "coil_driver/faults.hpp"
#include "coil_driver/firmware_link.hpp"
#include "coil_driver/pty_emulator.hpp"
#include "tests/coil_driver/link_helpers.hpp"
#include "tests/support/temp_dir.hpp"

namespace mmc::coil {
namespace {

using testing::pump_until;
using testing::seconds_now;
using ::testing::HasSubstr;

LinkSettings quick_link(const std::string& device) {
  LinkSettings s;
  s.device = device;
  s.reconnect_interval = 0.05;
  s.link_timeout = 0.3;
  return s;
}

TEST(FirmwareLink, SetPointsArriveAndTelemetryReturns) {
  mmc::testing::TempDir dir;
  PtyEmulator emulator(default_emulator_settings(), dir.path() / "coil", seconds_now());
  FirmwareLink link(quick_link((dir.path() / "coil").string()));
  int ups = 0;
  ASSERT_TRUE(pump_until(&emulator, link, [&] { return link.up(); }, 10.0,
                         [&](LinkEvent e) { ups += e == LinkEvent::kUp; }));
  EXPECT_EQ(ups, 1);
  ASSERT_TRUE(link.version());
  EXPECT_EQ(link.version()->firmware, "mmc-coil-emulator");

  const Vec3 wanted(1.5, -0.75, 0.25);
  const auto settled = [&] {
    const auto& t = link.telemetry();
    return t && (t->current - wanted).cwiseAbs().maxCoeff() < 2e-6;
  };
  ASSERT_TRUE(pump_until(&emulator, link, settled, 10.0, [&](LinkEvent) { link.send_setpoint(wanted); }));
  // The device holds exactly the quantised set-point and acknowledges recent sequence numbers.
  EXPECT_EQ(emulator.device().setpoints(), Vec3(1.5, -0.75, 0.25));
  EXPECT_EQ(link.telemetry()->faults, 0u);
  EXPECT_GT(link.telemetry()->last_seq, 0u);
  EXPECT_GT(link.counters().setpoints, 0u);
  EXPECT_EQ(link.counters().bad_frames, 0u);
  EXPECT_EQ(link.counters().missed, 0u);
}

TEST(FirmwareLink, PullingTheDeviceIsReportedAndTheLinkReconnects) {
  mmc::testing::TempDir dir;
  const auto path = dir.path() / "coil";
  auto emulator = std::make_unique<PtyEmulator>(default_emulator_settings(), path, seconds_now());
  FirmwareLink link(quick_link(path.string()));
  ASSERT_TRUE(pump_until(emulator.get(), link, [&] { return link.telemetry().has_value(); }));

  emulator.reset();  // the cable is pulled: terminal closed, link path gone
  bool lost = false;
  ASSERT_TRUE(pump_until(nullptr, link, [&] { return lost; }, 10.0,
                         [&](LinkEvent e) { lost = lost || e == LinkEvent::kLost; }));
  EXPECT_FALSE(link.up());
  EXPECT_FALSE(link.telemetry());
  EXPECT_EQ(link.counters().losses, 1u);
  EXPECT_FALSE(link.problem().empty());
  // While it is gone the link keeps trying, and says why it cannot.
  ASSERT_TRUE(pump_until(nullptr, link, [&] { return link.problem().find("cannot open") != std::string::npos; }));
  EXPECT_THAT(link.problem(), HasSubstr(path.string()));

  // The device comes back (on a new /dev/pts, same link): the host reconnects by itself.
  emulator = std::make_unique<PtyEmulator>(default_emulator_settings(), path, seconds_now());
  const Vec3 wanted(0.0, 2.0, 0.0);
  const auto flowing = [&] {
    return link.telemetry() && std::abs(link.telemetry()->current.y() - 2.0) < 2e-6;
  };
  ASSERT_TRUE(pump_until(emulator.get(), link, flowing, 10.0, [&](LinkEvent) { link.send_setpoint(wanted); }));
  EXPECT_EQ(link.counters().connects, 2u);
  EXPECT_EQ(link.counters().losses, 1u);
}

TEST(FirmwareLink, ASilentDeviceCountsAsLost) {
  mmc::testing::TempDir dir;
  PtyEmulator emulator(default_emulator_settings(), dir.path() / "coil", seconds_now());
  FirmwareLink link(quick_link((dir.path() / "coil").string()));
  ASSERT_TRUE(pump_until(&emulator, link, [&] { return link.up(); }));
  // The emulator stops answering (not serviced) but its terminal stays open.
  bool lost = false;
  ASSERT_TRUE(pump_until(nullptr, link, [&] { return lost; }, 10.0,
                         [&](LinkEvent e) { lost = lost || e == LinkEvent::kLost; }));
  EXPECT_THAT(link.problem(), HasSubstr("no answer from the device"));
}

TEST(CoilBackend, EmulatorBackendRunsTheWholeProtocolInProcess) {
  const CoilDriverConfig config =
      read_coil_driver_config(std::filesystem::path(MMC_SOURCE_DIR) / "tools/examples/coils/coils.json");
  const auto backend = make_backend(config, seconds_now());
  EXPECT_EQ(backend->name(), "emulator");
  const Vec3 setpoint(-1.0, 0.5, 2.0);
  BackendReading reading;
  const double deadline = seconds_now() + 10.0;
  while (seconds_now() < deadline) {
    reading = backend->exchange(setpoint, seconds_now());
    if (reading.current && (*reading.current - setpoint).cwiseAbs().maxCoeff() < 2e-6) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_TRUE(reading.link_ok) << reading.problem;
  ASSERT_TRUE(reading.current);
  EXPECT_LT((*reading.current - setpoint).cwiseAbs().maxCoeff(), 2e-6);
  ASSERT_TRUE(reading.temperature);
  EXPECT_NEAR(reading.temperature->x(), 25.0, 0.1);
  EXPECT_GT(reading.last_seq_seen, 0);
}

TEST(FirmwareLink, MissingDeviceIsNamed) {
  FirmwareLink link(quick_link("/nonexistent/mmc-coil-device"));
  EXPECT_EQ(link.service(0.0), LinkEvent::kNone);
  EXPECT_FALSE(link.up());
  EXPECT_THAT(link.problem(), HasSubstr("/nonexistent/mmc-coil-device: cannot open"));
}

}  // namespace
}  // namespace mmc::coil
