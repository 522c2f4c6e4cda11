// The simulated table as a node (mmc sim-node, tools/app/mmc/sim_node_command.cpp): field commands
// or coil currents in, cubes that turn and walk in MMC_SIM_TRUTH, and camera frames that decode.

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <algorithm>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <mmc/camera_frame_t.hpp>
#include <mmc/coil_cmd_t.hpp>
#include <mmc/field_cmd_t.hpp>
#include <mmc/lab_clock_t.hpp>
#include <mmc/sim_truth_t.hpp>

#include "coil_driver/coil_config.hpp"
#include "core/field_trajectory.hpp"
#include "core/json_io.hpp"
#include "core/structures.hpp"
#include "tests/lab/test_lab.hpp"
#include "tests/support/private_network.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/lab/config/lab_clock.hpp"
#include "tools/lab/config/lab_config.hpp"
#include "tools/lab/lcm_bridge/subscription.hpp"
#include "tools/lab/lcm_bridge/vision_convert.hpp"

namespace mmc {
namespace {

constexpr double kDegree = radians(1.0);

// Handles messages for `seconds` of wall time, calling `each` every `period` seconds.
template <class Each>
void run_for(lcm::LCM& lcm, double seconds, double period, Each&& each) {
  const double end = lab::LabClock::wall_seconds() + seconds;
  double next = 0.0;
  for (double now = lab::LabClock::wall_seconds(); now < end; now = lab::LabClock::wall_seconds()) {
    if (now >= next) {
      each();
      next = now + period;
    }
    lcm.handleTimeout(2);
  }
}

field_cmd_t command(const FieldState& field) {
  field_cmd_t m{};
  m.azimuth = field.azimuth;
  m.elevation = lcm_bridge::to_lcm(field.elevation);
  m.magnitude = 0.003;
  return m;
}

enum FieldRun { kOk = 0, kNoLcm = 10, kNoTruth = 11, kNoTurn = 12, kNoWalk = 13, kNoFrames = 14, kBadExit = 15 };

TEST(SimNode, FieldCommandsTurnAndWalkTheCubesAndFramesDecode) {
  const testing::TempDir dir;
  // Two cubes in the middle of the table, far from the walls they walk toward.
  Configuration placed;
  placed.workspace = {0.024, 0.02};
  placed.cube_radius = 0.001;
  placed.cubes = {{CubeType::kRed, {{0.008, 0.011}, 0.0}, std::nullopt},
                  {CubeType::kBlue, {{0.016, 0.011}, 0.0}, std::nullopt}};
  write_json_file(dir.path() / "start.json", to_json(placed));
  testing::TestLabOptions o;
  o.input = "field_cmd";
  o.coil_backend = "";
  o.initial = {{"configuration", "start.json"}};
  const std::filesystem::path lab_file = testing::write_test_lab(dir.path(), o);
  const lab::LabConfig lab = lab::read_lab_config(lab_file);
  const Configuration start = lab::initial_configuration(lab);
  const double r = start.cube_radius;
  const auto run = testing::run_in_private_network([&] {
    lcm::LCM lcm(testing::kTestLcmUrl);
    if (!lcm.good()) return static_cast<int>(kNoLcm);
    lcm_bridge::Inbox<sim_truth_t> truth(lcm, "MMC_SIM_TRUTH");
    lcm_bridge::Inbox<camera_frame_t> frames(lcm, "MMC_CAMERA");
    testing::ChildProcess node({MMC_BINARY, "sim-node", "--config", lab_file.string()});
    const auto wait_truth = [&] {
      for (int k = 0; k < 1500 && truth.empty(); ++k) lcm.handleTimeout(20);
      return !truth.empty();
    };
    if (!wait_truth()) return static_cast<int>(kNoTruth);

    // A quarter turn: every cube follows the field within a degree.
    const FieldState turned{start.field.azimuth + 90.0 * kDegree, Elevation::kNeutral};
    const field_cmd_t turn = command(turned);
    run_for(lcm, 1.5, 0.01, [&] { lcm.publish("MMC_FIELD_CMD", &turn); });
    truth.take();
    if (!wait_truth()) return static_cast<int>(kNoTruth);
    const Configuration after_turn = lcm_bridge::configuration_from_lcm(truth.messages().back().state);
    for (const CubeState& c : after_turn.cubes) {
      if (std::abs(wrap_angle(c.pose.theta - turned.azimuth)) > 1.0 * kDegree) {
        std::fprintf(stderr, "cube at %.2f° after a turn to %.2f°\n", c.pose.theta / kDegree, turned.azimuth / kDegree);
        return static_cast<int>(kNoTurn);
      }
    }

    // Three pivot-walking cycles streamed in lab time: each single cube walks
    // 3·2·sin(α/2)·|a| (|a| = 2 r_C), perpendicular to its axis.
    const double alpha = 40.0 * kDegree;
    const FieldTrajectory walk = expand({PivotWalk{alpha, 3}}, turned, {kPi / 8.0, 60.0});
    const lab::LabClock clock(lab.time_scale);
    run_for(lcm, walk.duration() / lab.time_scale + 1.0, 0.005,
            [&] {
              const field_cmd_t m = command(walk.at(clock.now()));
              lcm.publish("MMC_FIELD_CMD", &m);
            });
    truth.take();
    if (!wait_truth()) return static_cast<int>(kNoTruth);
    const Configuration after_walk = lcm_bridge::configuration_from_lcm(truth.messages().back().state);
    const double expected = 3.0 * 2.0 * std::sin(alpha / 2.0) * 2.0 * r;
    const Vec2 axis = face_direction(Face::kNorth, turned.azimuth);
    for (std::size_t i = 0; i < start.cubes.size(); ++i) {
      const Vec2 d = after_walk.cubes[i].pose.position - after_turn.cubes[i].pose.position;
      std::fprintf(stderr, "cube %zu walked %.2f r_C (formula %.2f), %.1f° off perpendicular\n", i, d.norm() / r,
                   expected / r, std::abs(std::asin(d.normalized().dot(axis))) / kDegree);
      // 20 %: the commands are sampled every 5 ms of wall time, 40 ms of lab time.
      if (std::abs(d.norm() - expected) > 0.2 * expected || std::abs(d.normalized().dot(axis)) > std::sin(10 * kDegree)) {
        return static_cast<int>(kNoWalk);
      }
    }

    // Frames: JPEG of the calibrated camera's size, stamped in lab time.
    if (frames.size() < 3) return static_cast<int>(kNoFrames);
    const camera_frame_t& a = frames.messages()[frames.size() - 2];
    const camera_frame_t& b = frames.messages().back();
    const cv::Mat image = lcm_bridge::image_from_lcm(b);
    if (b.encoding != camera_frame_t::ENCODING_JPEG || image.cols != lab.sim->camera.spec.width ||
        image.rows != lab.sim->camera.spec.height || b.seq <= a.seq || b.utime <= a.utime) {
      return static_cast<int>(kNoFrames);
    }
    return node.stop(SIGTERM, 10.0) == 0 ? static_cast<int>(kOk) : static_cast<int>(kBadExit);
  });
  MMC_REQUIRE_PRIVATE_NETWORK(run);
  EXPECT_EQ(run.exit_code, kOk) << "10 no LCM, 11 no truth, 12 no turn, 13 no walk, 14 no frames, 15 bad exit";
}

enum HoldRun { kHeld = 0, kHoldNoLcm = 10, kHoldNoClock = 11, kRanAhead = 12, kNeverReleased = 13 };

// Commands that say the lab time they are for hold the table near it: a commander slower than
// the table's time scale slows the table; a commander that stops no longer holds it.
TEST(SimNode, TheTableDoesNotRunAheadOfTheLabTimeItsCommandsAreFor) {
  const testing::TempDir dir;
  testing::TestLabOptions o;
  o.input = "field_cmd";
  o.coil_backend = "";
  const std::filesystem::path lab_file = testing::write_test_lab(dir.path(), o);
  const lab::LabConfig lab = lab::read_lab_config(lab_file);
  const auto run = testing::run_in_private_network([&] {
    lcm::LCM lcm(testing::kTestLcmUrl);
    if (!lcm.good()) return static_cast<int>(kHoldNoLcm);
    lcm_bridge::Inbox<lab_clock_t> clocks(lcm, "MMC_LAB_CLOCK");
    testing::ChildProcess node({MMC_BINARY, "sim-node", "--config", lab_file.string()});
    for (int k = 0; k < 1500 && clocks.empty(); ++k) lcm.handleTimeout(20);
    if (clocks.empty()) return static_cast<int>(kHoldNoClock);
    // A commander at a fifth of the lab's time scale, starting where the table is.
    const double start = clocks.messages().back().lab_time;
    const double wall_start = lab::LabClock::wall_seconds();
    const auto commanded = [&] { return start + 0.2 * lab.time_scale * (lab::LabClock::wall_seconds() - wall_start); };
    double furthest_ahead = 0.0;
    run_for(lcm, 1.5, 0.01, [&] {
      field_cmd_t m = command(FieldState{0.0, Elevation::kNeutral});
      m.lab_time = commanded();
      lcm.publish("MMC_FIELD_CMD", &m);
      if (!clocks.empty()) furthest_ahead = std::max(furthest_ahead, clocks.messages().back().lab_time - m.lab_time);
    });
    std::fprintf(stderr, "the table ran at most %.3f lab s ahead of its commands (%.2f s of commands)\n", furthest_ahead,
                 commanded() - start);
    if (furthest_ahead > 0.1 + 2.0 * lab.sim_params.time_step) return static_cast<int>(kRanAhead);
    // Commands stop: after a moment the table runs at its own pace again.
    const double held_at = clocks.messages().back().lab_time;
    run_for(lcm, 1.5, 0.01, [] {});
    if (clocks.messages().back().lab_time < held_at + 0.5 * lab.time_scale) return static_cast<int>(kNeverReleased);
    return node.stop(SIGTERM, 10.0) == 0 ? static_cast<int>(kHeld) : static_cast<int>(kRanAhead);
  });
  MMC_REQUIRE_PRIVATE_NETWORK(run);
  EXPECT_EQ(run.exit_code, kHeld) << "10 no LCM, 11 no lab clock, 12 ran ahead of its commands, 13 never released";
}

enum CoilRun { kCoilOk = 0, kCoilNoLcm = 10, kCoilNoTruth = 11, kWrongField = 12, kMovedByNothing = 13, kCoilBadExit = 14 };

TEST(SimNode, CoilCurrentsMakeTheFieldThroughTheCoilModel) {
  const testing::TempDir dir;
  testing::TestLabOptions o;
  o.coil_backend = "sim";  // the test sends the set-points itself
  const std::filesystem::path lab_file = testing::write_test_lab(dir.path(), o);
  const lab::LabConfig lab = lab::read_lab_config(lab_file);
  const coil::CoilDriverConfig& coils = *lab.coils;
  const auto run = testing::run_in_private_network([&] {
    lcm::LCM lcm(testing::kTestLcmUrl);
    if (!lcm.good()) return static_cast<int>(kCoilNoLcm);
    lcm_bridge::Inbox<sim_truth_t> truth(lcm, "MMC_SIM_TRUTH");
    testing::ChildProcess node({MMC_BINARY, "sim-node", "--config", lab_file.string()});
    const auto publish = [&](const coil::Vec3& current) {
      coil_cmd_t m{};
      for (int k = 0; k < 3; ++k) m.current[k] = current(k);
      lcm.publish("MMC_COIL_CMD", &m);
    };
    const auto field_now = [&]() -> std::optional<FieldState> {
      truth.take();
      for (int k = 0; k < 1500 && truth.empty(); ++k) lcm.handleTimeout(20);
      if (truth.empty()) return std::nullopt;
      const workspace_state_t& s = truth.messages().back().state;
      return FieldState{s.field_azimuth, lcm_bridge::elevation_from_lcm(s.elevation)};
    };
    // Ready: the node publishes its truth only once it has subscribed to the set-points.
    if (!field_now()) return static_cast<int>(kCoilNoTruth);
    const double phi = 2.1;
    const coil::Vec3 south_up = coils.model.currents(
        coil::field_vector({phi, coil::ElevationMode::kSouthUp, 0.0, 0.003}, coils.controller.command));
    // Set-points until the truth shows their field (or a generous deadline on a loaded machine).
    std::optional<FieldState> field;
    const double deadline = lab::LabClock::wall_seconds() + 60.0;
    do {
      run_for(lcm, 0.1, 0.01, [&] { publish(south_up); });
      field = field_now();
    } while (field && std::abs(field->azimuth - phi) > 1e-9 && lab::LabClock::wall_seconds() < deadline);
    const auto field_after = [&](const coil::Vec3& current) {
      run_for(lcm, 0.5, 0.01, [&] { publish(current); });
      return field_now();
    };
    if (!field) return static_cast<int>(kCoilNoTruth);
    if (std::abs(field->azimuth - phi) > 1e-9 || field->elevation != Elevation::kSouthUp) {
      std::fprintf(stderr, "field %.9f %s\n", field->azimuth, std::string(to_string(field->elevation)).c_str());
      return static_cast<int>(kWrongField);
    }
    // Coils off: the field stays as it was.
    const std::optional<FieldState> off = field_after(coil::Vec3::Zero());
    if (!off) return static_cast<int>(kCoilNoTruth);
    if (std::abs(off->azimuth - phi) > 1e-9) return static_cast<int>(kMovedByNothing);
    return node.stop(SIGTERM, 10.0) == 0 ? static_cast<int>(kCoilOk) : static_cast<int>(kCoilBadExit);
  });
  MMC_REQUIRE_PRIVATE_NETWORK(run);
  EXPECT_EQ(run.exit_code, kCoilOk) << "10 no LCM, 11 no truth, 12 wrong field, 13 moved by zero currents, 14 bad exit";
}

}  // namespace
}  // namespace mmc
