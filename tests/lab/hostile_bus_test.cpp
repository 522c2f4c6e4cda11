// A whole sim lab (mmcd with sim node, vision and coil driver) under hostile datagrams on every
// channel a node subscribes to: noise, truncations, junk, wrong fingerprints, negative and huge
// lengths, NaN and infinite values, a JPEG claiming 65000 × 65000 pixels, a state whose
// structure repeats a cell. Every node must live through it (same pid, still beating), count
// what it refused, keep the coil set-points inside their limits, and still stop cleanly with
// the coils at zero.

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <mmc/camera_frame_t.hpp>
#include <mmc/coil_cmd_t.hpp>
#include <mmc/coil_reset_t.hpp>
#include <mmc/coil_status_t.hpp>
#include <mmc/field_cmd_t.hpp>
#include <mmc/goal_t.hpp>
#include <mmc/heartbeat_t.hpp>
#include <mmc/lab_clock_t.hpp>
#include <mmc/separation_request_t.hpp>
#include <mmc/workspace_state_t.hpp>

#include "coil_driver/channels.hpp"
#include "coil_driver/coil_config.hpp"
#include "coil_driver/current_limits.hpp"
#include "core/json_io.hpp"
#include "tests/lab/test_lab.hpp"
#include "tests/support/hostile_datagrams.hpp"
#include "tests/support/child_checks.hpp"
#include "tests/support/private_network.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/lab/lcm_bridge/convert.hpp"
#include "tools/lab/lcm_bridge/subscription.hpp"

namespace mmc {
namespace {

using testing::Datagram;
using testing::encoded;

const std::string kDomino = std::string(MMC_SOURCE_DIR) + "/tools/examples/targets/domino.json";
const std::set<std::string> kNodes = {"mmcd", "sim", "vision", "coil-driver"};

using mmc::testing::ChildChecks;

struct Bus {
  lcm::LCM lcm{testing::kTestLcmUrl};
  lcm_bridge::Inbox<heartbeat_t> heartbeats{lcm, "MMC_HEARTBEAT"};
  lcm_bridge::Inbox<coil_status_t> coils{lcm, "MMC_COIL_STATUS"};
  lcm_bridge::Inbox<coil_cmd_t> setpoints{lcm, "MMC_COIL_CMD"};
  lcm_bridge::Inbox<camera_frame_t> frames{lcm, "MMC_CAMERA"};
  lcm_bridge::Inbox<workspace_state_t> states{lcm, "MMC_STATE"};
  lcm_bridge::Inbox<lab_clock_t> clocks{lcm, "MMC_LAB_CLOCK"};

  /// Handles messages until `done` or `seconds` pass, or the daemon exits; true when done.
  template <class Done>
  bool until(testing::ChildProcess& mmcd, double seconds, Done&& done) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < deadline && !mmcd.poll()) {
      lcm.handleTimeout(10);
      if (done()) return true;
    }
    return false;
  }
  /// The pid of each node that has beaten since the last take().
  std::map<std::string, int> beating() const {
    std::map<std::string, int> pids;
    for (const heartbeat_t& h : heartbeats.messages()) pids[h.node] = h.pid;
    return pids;
  }
};

// The frame's JPEG with its start-of-frame header claiming 65000 × 65000 pixels.
camera_frame_t giant_jpeg(camera_frame_t frame) {
  for (std::size_t k = 0; k + 9 < frame.data.size(); ++k) {
    if (frame.data[k] == 0xff && (frame.data[k + 1] == 0xc0 || frame.data[k + 1] == 0xc2)) {
      for (std::size_t at : {k + 5, k + 7}) {
        frame.data[at] = 65000 >> 8;
        frame.data[at + 1] = 65000 & 0xff;
      }
      break;
    }
  }
  frame.width = frame.height = 65000;
  return frame;
}

// The state with its first structure's first cell twice.
workspace_state_t repeated_cell(workspace_state_t state) {
  if (state.structures.empty() || state.structures[0].cells.empty()) return state;
  structure_t& s = state.structures[0];
  s.cells.push_back(s.cells[0]);
  s.cubes.push_back(s.cubes[0]);
  ++s.num_cells;
  return state;
}

std::string file_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

int survive_hostile_datagrams(const std::filesystem::path& lab, const std::filesystem::path& log,
                              const coil::CoilDriverConfig& coils) {
  ChildChecks check;
  Bus bus;
  if (!bus.lcm.good()) return 90;
  testing::ChildProcess mmcd({MMC_MMCD, "--config", lab.string(), "--goal", kDomino, "--timeout", "600"},
                             {.log_file = log});
  // Ready: every node beats, and the lab has said one of each message it subscribes to.
  const bool ready = bus.until(mmcd, 120.0, [&] {
    return bus.beating().size() == kNodes.size() && !bus.frames.empty() && !bus.states.empty() &&
           !bus.clocks.empty() && !bus.setpoints.empty();
  });
  if (!ready) return 91;
  const std::map<std::string, int> pids = bus.beating();

  field_cmd_t field{};
  field.seq = 1;
  field.azimuth = 0.3;
  field.elevation = field_cmd_t::ELEVATION_NEUTRAL;
  field.magnitude = 0.003;
  coil_reset_t reset{};
  reset.requested_by = "hostile_bus_test";
  separation_request_t separate{};
  separate.goal = "hostile_bus_test";
  separate.cubes = {0, 1};
  separate.num_cubes = 2;
  const std::map<std::string, std::vector<Datagram>> channels = {
      {"MMC_FIELD_CMD", testing::hostile_datagrams(encoded(field))},
      {"MMC_COIL_RESET", testing::hostile_datagrams(encoded(reset))},
      {"MMC_COIL_CMD", testing::hostile_datagrams(encoded(bus.setpoints.messages().back()))},
      {"MMC_CAMERA", testing::hostile_datagrams(encoded(bus.frames.messages().back()), {.max_offset = 56})},
      {"MMC_STATE", testing::hostile_datagrams(encoded(bus.states.messages().back()))},
      {"MMC_LAB_CLOCK", testing::hostile_datagrams(encoded(bus.clocks.messages().back()))},
      {"MMC_GOAL", testing::hostile_datagrams(encoded(lcm_bridge::to_lcm(read_target_file(kDomino), {0, 1})))},
      {"MMC_SEPARATE", testing::hostile_datagrams(encoded(separate))},  // the example lab's hand
  };
  const auto publish = [&](const std::string& channel, const Datagram& d) {
    bus.lcm.publish(channel, d.data(), static_cast<unsigned int>(d.size()));
  };
  publish("MMC_CAMERA", encoded(giant_jpeg(bus.frames.messages().back())));
  publish("MMC_STATE", encoded(repeated_cell(bus.states.messages().back())));
  std::size_t sent = 2;
  for (const auto& [channel, datagrams] : channels) {
    for (const Datagram& d : datagrams) {
      publish(channel, d);
      // Paced, so that the datagrams reach the nodes instead of overflowing socket buffers.
      if (++sent % 8 == 0) bus.lcm.handleTimeout(1);
      if (mmcd.poll()) break;
    }
  }
  std::fprintf(stderr, "sent %zu hostile datagrams\n", sent);
  check.expect(!mmcd.poll(), "mmcd exited during the hostile datagrams");

  // After the blast: every node beats again, as the same process.
  bus.heartbeats.take();
  const bool alive = bus.until(mmcd, 60.0, [&] { return bus.beating().size() == kNodes.size(); });
  check.expect(alive, "not every node beats after the hostile datagrams");
  for (const auto& [node, pid] : bus.beating()) {
    check.expect(pids.at(node) == pid, node + " was restarted: pid " + std::to_string(pids.at(node)) + " then " +
                                           std::to_string(pid));
  }
  const std::int64_t refused = bus.coils.empty() ? 0 : bus.coils.messages().back().commands_rejected;
  check.expect(refused > 0, "the coil driver counted no refused message");

  // Never outside the limits, whatever the bus said.
  for (const coil_status_t& s : bus.coils.messages()) {
    const coil::Vec3 setpoint(s.setpoint[0], s.setpoint[1], s.setpoint[2]);
    check.expect(coil::within_limits(setpoint, coils.controller.limits),
                 "coil set-point outside the limits: " + std::to_string(setpoint.norm()) + " A");
  }

  mmcd.signal(SIGTERM);
  bus.coils.take();
  bus.until(mmcd, 60.0, [] { return false; });
  // 1 is a goal that failed: hostile states and clocks that decode are not authenticated and
  // may mislead the executor. Anything else is a crash or a lab that did not stop cleanly.
  const int code = mmcd.stop(0, 10.0);
  check.expect(code == 0 || code == 1, "mmcd exit code after SIGTERM " + std::to_string(code));
  check.expect(!bus.coils.empty(), "no coil status after SIGTERM");
  if (!bus.coils.empty()) {
    const coil_status_t& last = bus.coils.messages().back();
    for (double i : last.current) {
      check.expect(last.link_ok && std::abs(i) <= coils.zero_current_tolerance, "coils not at zero after the stop");
    }
  }
  const std::string text = file_text(log);
  // The safety channels are authenticated (tools/lab/lcm_bridge/message_auth.hpp): none of the test's
  // field commands, resets or goals was applied, however well it decoded.
  for (const char* line : {"coil-driver: rejected a message on MMC_FIELD_CMD: not authenticated",
                           "coil-driver: rejected a message on MMC_COIL_RESET: not authenticated",
                           "mmcd: rejected a message on MMC_GOAL: not authenticated",
                           "sim-node: rejected a message on MMC_SEPARATE: not authenticated"}) {
    check.expect(text.find(line) != std::string::npos, std::string("no \"") + line + "\"");
  }
  check.expect(text.find("reset by hostile_bus_test") == std::string::npos, "a stranger's reset was applied");
  check.expect(text.find("the hand pulled") == std::string::npos, "a stranger's separation request was carried out");
  for (const char* channel : {"MMC_FIELD_CMD", "MMC_COIL_RESET", "MMC_COIL_CMD", "MMC_CAMERA", "MMC_STATE",
                              "MMC_LAB_CLOCK", "MMC_GOAL", "MMC_SEPARATE"}) {
    check.expect(text.find(std::string("rejected a message on ") + channel) != std::string::npos,
                 std::string("no rejection logged for ") + channel);
  }
  return check.failures;
}

TEST(HostileBus, EveryNodeLivesThroughHostileDatagramsAndTheCoilsStayInTheirLimits) {
  const testing::TempDir dir;
  testing::TestLabOptions o;
  o.initial = {{"random_seed", 4}, {"allow_contacts", false}};
  const std::filesystem::path lab = testing::write_test_lab(dir.path(), o);
  const coil::CoilDriverConfig coils = coil::read_coil_driver_config(dir.path() / "coils.json");
  const auto log = dir.path() / "mmcd.log";
  const auto run = testing::run_in_private_network([&] {
    try {
      return survive_hostile_datagrams(lab, log, coils);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "exception: %s\n", e.what());
      return 100;
    }
  });
  MMC_REQUIRE_PRIVATE_NETWORK(run);
  EXPECT_EQ(run.exit_code, 0) << "failed checks (see above); 90 no LCM, 91 the lab never became ready";
  if (run.exit_code != 0) std::fprintf(stderr, "---- mmcd log\n%s----\n", file_text(log).c_str());
}

}  // namespace
}  // namespace mmc
