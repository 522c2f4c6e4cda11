// `mmc coil-driver` as an LCM node in a private network namespace: field commands in,
// set-points and status out, the watchdog and reset over LCM, and a stop signal that leaves
// the coils at zero — seen by the device (the emulator), not taken from the node's word.

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <optional>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <mmc/coil_cmd_t.hpp>
#include <mmc/coil_reset_t.hpp>
#include <mmc/coil_status_t.hpp>
#include <mmc/field_cmd_t.hpp>
#include <mmc/heartbeat_t.hpp>
#include <nlohmann/json.hpp>

#include "coil_driver/coil_config.hpp"
#include "coil_driver/field_command.hpp"
#include "coil_driver/firmware_link.hpp"
#include "tests/coil_driver/link_helpers.hpp"
#include "tests/support/child_checks.hpp"
#include "tests/support/private_network.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/lab/lcm_bridge/message_auth.hpp"
#include "tools/lab/lcm_bridge/subscription.hpp"

namespace mmc::coil {
namespace {

using coil::testing::seconds_now;

const std::filesystem::path kExample = std::filesystem::path(MMC_SOURCE_DIR) / "tools/examples/coils/coils.json";

using mmc::testing::ChildChecks;

void run_namespaced(const std::function<int()>& body) {
  const auto run = mmc::testing::run_in_private_network([&] {
    try {
      return body();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "exception: %s\n", e.what());
      return 100;
    }
  });
  if (run.skipped) {
    if (geteuid() == 0) FAIL() << "cannot make a private network namespace as root: " << *run.skipped;
    GTEST_SKIP() << "private network namespace not permitted here: " << *run.skipped;
  }
  EXPECT_EQ(run.exit_code, 0) << "failed checks in the namespaced run (see the log above)";
}

// The example configuration with another backend and, when given, another watchdog timeout.
std::filesystem::path write_config(const std::filesystem::path& dir, const nlohmann::json& backend,
                                   std::optional<double> watchdog_timeout = std::nullopt) {
  std::ifstream in(kExample);
  nlohmann::json doc = nlohmann::json::parse(in);
  doc["backend"] = backend;
  if (watchdog_timeout) doc["watchdog_timeout"] = *watchdog_timeout;
  const auto path = dir / "coils.json";
  std::ofstream(path) << doc.dump(2);
  return path;
}

// The test's side of the bus: publishes field commands, collects what the node says.
class Bus {
 public:
  Bus()
      : lcm_(mmc::testing::kTestLcmUrl),
        cmds_(lcm_, "MMC_COIL_CMD"),
        statuses_(lcm_, "MMC_COIL_STATUS"),
        heartbeats_(lcm_, "MMC_HEARTBEAT") {}

  /// Field commands and resets are signed with `key` from here on (none: unsigned).
  void sign_with(std::optional<lcm_bridge::AuthKey> key) { key_ = std::move(key); }

  void command(const FieldCommand& c) {
    field_cmd_t m{};
    m.utime = lcm_bridge::wall_utime();
    m.seq = seq_++;
    m.azimuth = c.azimuth;
    m.elevation = c.elevation == ElevationMode::kSouthUp ? field_cmd_t::ELEVATION_SOUTH_UP : field_cmd_t::ELEVATION_NEUTRAL;
    m.elevation_angle = 0.0;
    m.magnitude = c.magnitude;
    if (key_) lcm_bridge::sign(m, *key_);
    lcm_.publish("MMC_FIELD_CMD", &m);
    last_command_ = m;
  }
  /// The last field command again, as a recording would play it.
  void replay_last_command() { lcm_.publish("MMC_FIELD_CMD", &last_command_); }
  void reset() {
    coil_reset_t r{};
    r.utime = lcm_bridge::wall_utime();
    r.seq = reset_seq_++;
    r.requested_by = "coil_node_test";
    if (key_) lcm_bridge::sign(r, *key_);
    lcm_.publish("MMC_COIL_RESET", &r);
  }
  /// Handles messages, commanding `c` every 20 ms when given, until `done` or `timeout_s`.
  bool spin_until(const std::function<bool()>& done, const FieldCommand* c, double timeout_s = 10.0) {
    const double deadline = seconds_now() + timeout_s;
    double next_command = 0.0;
    while (seconds_now() < deadline) {
      if (c != nullptr && seconds_now() >= next_command) {
        command(*c);
        next_command = seconds_now() + 0.02;
      }
      lcm_.handleTimeout(5);
      if (done()) return true;
    }
    return false;
  }
  const std::vector<coil_cmd_t>& cmds() const { return cmds_.messages(); }
  const std::vector<coil_status_t>& statuses() const { return statuses_.messages(); }
  const std::vector<heartbeat_t>& heartbeats() const { return heartbeats_.messages(); }
  std::int64_t last_sent_seq() const { return seq_ - 1; }

 private:
  lcm::LCM lcm_;
  lcm_bridge::Inbox<coil_cmd_t> cmds_;
  lcm_bridge::Inbox<coil_status_t> statuses_;
  lcm_bridge::Inbox<heartbeat_t> heartbeats_;
  std::int64_t seq_ = 0;
  std::int64_t reset_seq_ = 0;
  std::optional<lcm_bridge::AuthKey> key_;
  field_cmd_t last_command_{};
};

double max_error(const double (&a)[3], const Vec3& b) {
  double e = 0.0;
  for (int k = 0; k < 3; ++k) e = std::max(e, std::abs(a[k] - b(k)));
  return e;
}

const FieldCommand kCommand{0.6, ElevationMode::kSouthUp, 0.0, 0.003};

int serial_backend_round_trip() {
  ChildChecks check;
  mmc::testing::TempDir dir;
  const auto device = dir.path() / "coil";
  // The device side, in its own process; its watchdog is long so that it cannot be what
  // brings the currents to zero in this test.
  mmc::testing::ChildProcess emulator({MMC_BINARY, "coil-emulator", "--pty", "--link", device.string(),
                                       "--config", kExample.string(), "--watchdog", "60"});
  const double deadline = seconds_now() + 10.0;
  while (!std::filesystem::exists(device) && seconds_now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!std::filesystem::exists(device)) return 50;
  // A long watchdog too: a loaded CI machine may stall this test's command stream for longer
  // than the example's 0.5 s, and here the watchdog must not be what stops the currents.
  const auto config_path = write_config(dir.path(), {{"kind", "serial"}, {"device", device.string()}}, 3.0);
  const CoilDriverConfig config = read_coil_driver_config(config_path);
  const Vec3 expected = config.model.currents(field_vector(kCommand, config.controller.command));

  Bus bus;
  mmc::testing::ChildProcess driver({MMC_BINARY, "coil-driver", "--config", config_path.string(),
                                     "--lcm-url", mmc::testing::kTestLcmUrl});
  // Field commands in; set-points out; the device's measured currents come back in the status.
  const bool settled = bus.spin_until([&] {
    return !bus.statuses().empty() && bus.statuses().back().link_ok &&
           max_error(bus.statuses().back().current, expected) < 1e-4;
  }, &kCommand);
  check.expect(settled, "status never showed the device at the commanded currents");
  if (!settled) return check.failures;
  const coil_cmd_t& cmd = bus.cmds().back();
  check.expect(max_error(cmd.current, expected) < 1e-9, "set-points differ from M^-1 (b - b0)");
  check.expect(cmd.field_cmd_seq >= 0 && cmd.field_cmd_seq <= bus.last_sent_seq(), "field_cmd_seq not one of ours");
  check.expect(!cmd.saturated && cmd.scale == 1.0, "an in-range command was saturated");
  check.expect(cmd.field[2] < 0.0, "south-up must point the field down");
  const coil_status_t& status = bus.statuses().back();
  check.expect(status.backend == "serial", "backend is " + status.backend);
  check.expect(status.faults == 0 && status.device_faults == 0, "faults while driving");
  check.expect(status.last_seq_seen > 0, "the device acknowledged no set-point");
  check.expect(max_error(status.setpoint, expected) < 1e-9, "status set-point");

  // SIGTERM while the commands keep coming: the node must ramp down anyway.
  kill(driver.pid(), SIGTERM);
  bus.spin_until([] { return false; }, &kCommand, 0.5);
  const int exit_code = driver.stop(0, 10.0);
  check.expect(exit_code == 0, "coil-driver exit code " + std::to_string(exit_code));
  bus.spin_until([] { return false; }, nullptr, 0.1);
  check.expect(max_error(bus.cmds().back().current, Vec3::Zero()) == 0.0, "last set-point not zero");
  check.expect(max_error(bus.statuses().back().current, Vec3::Zero()) <= config.zero_current_tolerance,
               "last status does not show zero current");
  check.expect((bus.statuses().back().faults & coil_status_t::FAULT_WATCHDOG) == 0,
               "the watchdog, not the stop, brought the currents down");

  // Ask the device itself, over its own link, after the driver has gone.
  LinkSettings probe;
  probe.device = device.string();
  FirmwareLink link(probe);
  const bool answered = coil::testing::pump_until(nullptr, link, [&] { return link.telemetry().has_value(); });
  check.expect(answered, "the emulator did not answer after the driver exited");
  if (answered) {
    check.expect(link.telemetry()->current.cwiseAbs().maxCoeff() <= 1e-3, "the device still drives current");
    check.expect(link.telemetry()->faults == 0, "the device latched a fault: " + std::to_string(link.telemetry()->faults));
  }
  return check.failures;
}

int sim_backend_watchdog_reset_and_sigint() {
  ChildChecks check;
  mmc::testing::TempDir dir;
  const auto config_path = write_config(dir.path(), {{"kind", "sim"}});
  const CoilDriverConfig config = read_coil_driver_config(config_path);
  const Vec3 expected = config.model.currents(field_vector(kCommand, config.controller.command));
  Bus bus;
  mmc::testing::ChildProcess driver({MMC_BINARY, "coil-driver", "--config", config_path.string(),
                                     "--lcm-url", mmc::testing::kTestLcmUrl});
  const auto at = [&](const Vec3& want) {
    return [&bus, want] { return !bus.cmds().empty() && max_error(bus.cmds().back().current, want) < 1e-9; };
  };
  check.expect(bus.spin_until(at(expected), &kCommand), "sim set-points never reached the command");
  check.expect(bus.statuses().empty() || bus.statuses().back().backend == "sim", "backend name");

  // Commands stop: the watchdog ramps to zero and latches.
  const auto watchdog = [&] {
    return !bus.statuses().empty() && (bus.statuses().back().faults & coil_status_t::FAULT_WATCHDOG) &&
           at(Vec3::Zero())();
  };
  check.expect(bus.spin_until(watchdog, nullptr), "no watchdog fault after commands stopped");
  const auto alarmed = [&] {
    return !bus.heartbeats().empty() && bus.heartbeats().back().node == "coil-driver" &&
           bus.heartbeats().back().status == heartbeat_t::STATUS_ERROR;
  };
  check.expect(bus.spin_until(alarmed, nullptr), "the heartbeat does not report the latched fault");
  // Latched: commands are refused and counted until a reset.
  const auto refused = [&] { return !bus.statuses().empty() && bus.statuses().back().commands_rejected > 0; };
  check.expect(bus.spin_until(refused, &kCommand), "commands were not refused while latched");
  check.expect(at(Vec3::Zero())(), "currents moved while latched");
  bus.reset();
  check.expect(bus.spin_until(at(expected), &kCommand), "after the reset the command was not followed");
  check.expect(bus.spin_until([&] { return bus.statuses().back().faults == 0; }, &kCommand),
               "faults did not clear after the reset");

  const int exit_code = driver.stop(SIGINT, 10.0);
  check.expect(exit_code == 0, "coil-driver exit code on SIGINT " + std::to_string(exit_code));
  bus.spin_until([] { return false; }, nullptr, 0.1);
  check.expect(max_error(bus.cmds().back().current, Vec3::Zero()) == 0.0, "last set-point not zero after SIGINT");
  return check.failures;
}

// With --auth-key: a stranger's commands and resets, and a replayed command, are refused and
// counted; they move nothing, feed no watchdog and clear no fault. The lab's own are applied.
int strangers_and_replays_are_refused() {
  ChildChecks check;
  mmc::testing::TempDir dir;
  const auto config_path = write_config(dir.path(), {{"kind", "sim"}});
  const CoilDriverConfig config = read_coil_driver_config(config_path);
  const Vec3 expected = config.model.currents(field_vector(kCommand, config.controller.command));
  const auto key_file = dir.path() / "lab.key";
  const lcm_bridge::AuthKey lab_key = lcm_bridge::AuthKey::generate();
  lab_key.write(key_file);
  Bus bus;
  mmc::testing::ChildProcess driver({MMC_BINARY, "coil-driver", "--config", config_path.string(), "--lcm-url",
                                     mmc::testing::kTestLcmUrl, "--auth-key", key_file.string()});
  const auto ready = [&] { return !bus.statuses().empty(); };
  check.expect(bus.spin_until(ready, nullptr), "no coil status");
  const auto at = [&](const Vec3& want) {
    return [&bus, want] { return !bus.cmds().empty() && max_error(bus.cmds().back().current, want) < 1e-9; };
  };
  const auto rejected_more_than = [&](std::int64_t n) {
    return [&bus, n] { return !bus.statuses().empty() && bus.statuses().back().commands_rejected > n; };
  };

  // A stranger (unsigned, then signed with another key) drives nothing.
  check.expect(bus.spin_until(rejected_more_than(20), &kCommand), "unsigned commands were not refused");
  bus.sign_with(lcm_bridge::AuthKey::generate());
  check.expect(bus.spin_until(rejected_more_than(40), &kCommand), "a stranger's commands were not refused");
  for (const coil_cmd_t& c : bus.cmds()) check.expect(max_error(c.current, Vec3::Zero()) == 0.0, "a stranger moved the coils");

  // The lab's key drives the coils.
  bus.sign_with(lab_key);
  check.expect(bus.spin_until(at(expected), &kCommand), "the lab's signed commands were not followed");

  // Only copies of the last command: refused, so the watchdog runs out and latches.
  const std::int64_t before = bus.statuses().back().commands_rejected;
  const double deadline = seconds_now() + 10.0;
  bool latched = false;
  while (!latched && seconds_now() < deadline) {
    bus.replay_last_command();
    bus.spin_until([] { return false; }, nullptr, 0.02);
    latched = !bus.statuses().empty() && (bus.statuses().back().faults & coil_status_t::FAULT_WATCHDOG) && at(Vec3::Zero())();
  }
  check.expect(latched, "replayed commands fed the watchdog");
  check.expect(bus.statuses().back().commands_rejected > before, "replayed commands were not counted");

  // A stranger's reset leaves the fault latched; the lab's clears it.
  bus.sign_with(lcm_bridge::AuthKey::generate());
  const std::int64_t before_reset = bus.statuses().back().commands_rejected;
  for (int k = 0; k < 5; ++k) bus.reset();
  check.expect(bus.spin_until(rejected_more_than(before_reset + 4), nullptr), "a stranger's resets were not refused");
  check.expect((bus.statuses().back().faults & coil_status_t::FAULT_WATCHDOG) != 0, "a stranger's reset cleared the fault");
  bus.sign_with(lab_key);
  bus.reset();
  check.expect(bus.spin_until([&] { return (bus.statuses().back().faults & coil_status_t::FAULT_WATCHDOG) == 0; }, nullptr),
               "the lab's reset did not clear the fault");
  check.expect(driver.stop(SIGTERM, 10.0) == 0, "coil-driver did not stop cleanly");
  return check.failures;
}

TEST(CoilNode, WithAKeyStrangersAndReplaysAreRefusedAndTheLabsCommandsApplied) {
  run_namespaced(strangers_and_replays_are_refused);
}

TEST(CoilNode, SerialBackendFieldCommandsInSetPointsOutAndSigtermLeavesTheDeviceAtZero) {
  run_namespaced(serial_backend_round_trip);
}

TEST(CoilNode, SimBackendWatchdogLatchesOverLcmResetClearsAndSigintStops) {
  run_namespaced(sim_backend_watchdog_reset_and_sigint);
}

}  // namespace
}  // namespace mmc::coil
