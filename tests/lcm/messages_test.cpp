// Every LCM message type survives publish → receive over memq:// unchanged, and a datagram
// whose lengths its bytes cannot hold does not decode (lcm_types/harden_decoders.cmake).

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <mmc/camera_frame_t.hpp>
#include <mmc/coil_cmd_t.hpp>
#include <mmc/coil_status_t.hpp>
#include <mmc/field_cmd_t.hpp>
#include <mmc/goal_t.hpp>
#include <mmc/heartbeat_t.hpp>
#include <mmc/plan_t.hpp>
#include <mmc/sim_truth_t.hpp>
#include <mmc/tag_detections_t.hpp>
#include <mmc/workspace_state_t.hpp>

#include "tests/support/hostile_datagrams.hpp"
#include "tools/lab/lcm_bridge/subscription.hpp"

namespace mmc {
namespace {

using testing::encoded;

// Publishes `sent` and returns what a subscriber on the same bus received.
template <class M>
M round_trip(const M& sent) {
  lcm::LCM bus("memq://");
  EXPECT_TRUE(bus.good());
  lcm_bridge::Inbox<M> inbox(bus, "TEST");
  bus.publish("TEST", &sent);
  while (inbox.empty()) {
    if (bus.handleTimeout(1000) <= 0) break;
  }
  EXPECT_EQ(inbox.size(), 1u);
  M received = inbox.empty() ? M{} : inbox.messages().front();
  // Encoding is a function of the values, so equal bytes mean equal values.
  EXPECT_EQ(encoded(received), encoded(sent));
  return received;
}

workspace_state_t sample_state() {
  workspace_state_t s{};
  s.utime = 1700000000123456;
  s.seq = 42;
  s.width = 0.05;
  s.height = 0.04;
  s.cube_radius = 0.001;
  s.field_azimuth = -1.25;
  s.elevation = field_cmd_t::ELEVATION_SOUTH_UP;
  for (int i = 0; i < 3; ++i) {
    cube_state_t c{};
    c.id = i;
    c.type = i % 2 ? cube_state_t::TYPE_BLUE : cube_state_t::TYPE_RED;
    c.x = 0.01 * i;
    c.y = 0.02;
    c.theta = 0.1 * i;
    c.vx = 1e-4;
    c.vy = -2e-4;
    c.omega = 0.5;
    c.age = 10 + i;
    c.misses = i;
    c.quality = 0.75;
    s.cubes.push_back(c);
  }
  s.num_cubes = 3;
  structure_t st{};
  for (int i = 0; i < 2; ++i) {
    grid_cell_t g{};
    g.x = i;
    g.y = 0;
    g.type = i % 2 ? cube_state_t::TYPE_BLUE : cube_state_t::TYPE_RED;
    st.cells.push_back(g);
    st.cubes.push_back(i);
  }
  st.num_cells = 2;
  s.structures = {st};
  s.num_structures = 1;
  return s;
}

TEST(LcmMessages, CameraFrame) {
  camera_frame_t f{};
  f.utime = 5;
  f.seq = 6;
  f.camera = "sim";
  f.width = 4;
  f.height = 3;
  f.stride = 4;
  f.pixel_format = camera_frame_t::PIXEL_GRAY8;
  f.encoding = camera_frame_t::ENCODING_RAW;
  for (int i = 0; i < 12; ++i) f.data.push_back(static_cast<std::uint8_t>(i * 20));
  f.size = 12;
  const camera_frame_t r = round_trip(f);
  EXPECT_EQ(r.data, f.data);
  EXPECT_EQ(r.camera, "sim");
}

// Overwrites the big-endian int32 at `offset`.
void put_int32(std::vector<std::uint8_t>& bytes, std::size_t offset, std::uint32_t value) {
  for (int k = 0; k < 4; ++k) bytes[offset + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(value >> (24 - 8 * k));
}

TEST(LcmMessages, LengthsTheDatagramCannotHoldDoNotDecode) {
  camera_frame_t f{};
  f.camera = "sim";
  f.data = {1, 2, 3};
  f.size = 3;
  const std::vector<std::uint8_t> valid = encoded(f);
  constexpr std::size_t kCameraLength = 8 + 16;            // after the fingerprint, utime and seq
  constexpr std::size_t kSize = kCameraLength + 4 + 4 + 12 + 2;  // after camera, width, height, stride, two bytes
  for (const std::uint32_t length : {0u, 0xffffffffu, 0x80000000u}) {
    std::vector<std::uint8_t> bytes = valid;
    put_int32(bytes, kCameraLength, length);
    camera_frame_t decoded;
    EXPECT_LT(decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())), 0) << "string length " << length;
  }
  for (const std::uint32_t count : {0xffffffffu, 0x7fffffffu, 4u}) {
    std::vector<std::uint8_t> bytes = valid;
    put_int32(bytes, kSize, count);
    camera_frame_t decoded;
    EXPECT_LT(decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())), 0) << "array size " << count;
    EXPECT_LE(decoded.data.capacity(), bytes.size()) << "allocated for a count the datagram cannot hold";
  }
  camera_frame_t decoded;
  EXPECT_EQ(decoded.decode(valid.data(), 0, static_cast<int>(valid.size())), static_cast<int>(valid.size()));
  EXPECT_EQ(decoded.data, f.data);
}

TEST(LcmMessages, TagDetections) {
  tag_detections_t t{};
  t.utime = 7;
  t.seq = 8;
  t.frame_utime = 6;
  t.frame_seq = 5;
  t.family = "tag36h11";
  t.detect_ms = 3.5;
  tag_detection_t d{};
  d.id = 17;
  d.hamming = 0;
  d.decision_margin = 80.5;
  d.center[0] = 100.25;
  d.center[1] = 200.75;
  for (int k = 0; k < 4; ++k) {
    d.corners[k][0] = k;
    d.corners[k][1] = -k;
  }
  t.detections = {d, d};
  t.num_detections = 2;
  const tag_detections_t r = round_trip(t);
  ASSERT_EQ(r.detections.size(), 2u);
  EXPECT_EQ(r.detections[1].id, 17);
  EXPECT_EQ(r.detections[0].corners[3][1], -3.0);
}

TEST(LcmMessages, WorkspaceStateAndSimTruth) {
  const workspace_state_t r = round_trip(sample_state());
  EXPECT_EQ(r.cubes[2].theta, 0.2);
  EXPECT_EQ(r.structures[0].cubes[1], 1);
  sim_truth_t truth{};
  truth.utime = 1;
  truth.seq = 2;
  truth.sim_time = 12.5;
  truth.state = sample_state();
  EXPECT_EQ(round_trip(truth).state.num_cubes, 3);
}

TEST(LcmMessages, GoalAndPlan) {
  goal_t g{};
  g.utime = 1;
  g.seq = 2;
  g.name = "L";
  g.strategy = "min-dist";
  g.timeout_s = 60;
  g.cells = sample_state().structures[0].cells;
  g.num_cells = 2;
  EXPECT_EQ(round_trip(g).cells[1].x, 1);
  plan_t p{};
  p.utime = 3;
  p.seq = 4;
  p.goal_seq = 2;
  p.state_seq = 42;
  p.success = true;
  p.failure = "";
  p.cost = 12.5;
  p.planning_time_s = 0.25;
  p.n_local = 3;
  p.n_config = 4;
  motion_t m{};
  m.kind = motion_t::KIND_PIVOT_WALK;
  m.angle = 0.3;
  m.cycles = 5;
  m.seconds = 0;
  m.elevation = 0;
  p.motions = {m};
  p.num_motions = 1;
  EXPECT_EQ(round_trip(p).motions[0].cycles, 5);
}

TEST(LcmMessages, FieldAndCoils) {
  field_cmd_t f{};
  f.utime = 1;
  f.seq = 2;
  f.azimuth = 0.5;
  f.elevation = field_cmd_t::ELEVATION_EXPLICIT;
  f.elevation_angle = 0.2;
  f.magnitude = 0.01;
  EXPECT_EQ(round_trip(f).elevation_angle, 0.2);
  coil_cmd_t c{};
  c.utime = 3;
  c.seq = 4;
  c.field_cmd_seq = 2;
  for (int k = 0; k < 3; ++k) {
    c.current[k] = 1.5 * k;
    c.field[k] = 1e-3 * k;
  }
  c.saturated = true;
  c.scale = 0.5;
  EXPECT_EQ(round_trip(c).current[2], 3.0);
  coil_status_t s{};
  s.utime = 5;
  s.seq = 6;
  s.backend = "emulator";
  s.link_ok = true;
  for (int k = 0; k < 3; ++k) {
    s.current[k] = k;
    s.temperature[k] = 25 + k;
  }
  s.faults = static_cast<int32_t>(coil_status_t::FAULT_WATCHDOG) | static_cast<int32_t>(coil_status_t::FAULT_LINK);
  s.last_seq_seen = 4;
  EXPECT_EQ(round_trip(s).faults, 9);
}

TEST(LcmMessages, Heartbeat) {
  heartbeat_t h{};
  h.utime = 1;
  h.seq = 2;
  h.node = "vision";
  h.pid = 1234;
  h.status = heartbeat_t::STATUS_WARN;
  h.message = "camera slow";
  EXPECT_EQ(round_trip(h).message, "camera slow");
}

}  // namespace
}  // namespace mmc
