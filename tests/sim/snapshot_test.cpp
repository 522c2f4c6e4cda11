// Snapshots: exact save and load, and bit-identical replays, also across threads.

#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/json_io.hpp"
#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"
#include "tests/support/shapes.hpp"

namespace mmc::sim {
namespace {

using testing::shape_from_rows;

constexpr double kR = 0.0005;

// A busy scene: structures close enough to interact while walking and turning.
Configuration scene() {
  Configuration c = testing::empty_workspace(40, 40, kR, 0.4);
  const auto add = [&](const Polyomino& p, Vec2 at_rc) {
    const auto cubes = testing::place_shape(p, {at_rc * kR, 0.4}, kR);
    c.cubes.insert(c.cubes.end(), cubes.begin(), cubes.end());
  };
  add(shape_from_rows({"R.", "BR"}), {10, 10});
  add(Polyomino::single(CubeType::kBlue), {16, 11});
  add(shape_from_rows({"RB"}), {12, 18});
  add(Polyomino::single(CubeType::kRed), {30, 30});
  return c;
}

const std::vector<Motion> kMotions = {PivotWalk{0.5, 3}, Rotate{-1.0}, Wait{0.5}, PivotWalk{-0.3, 2}};

Configuration run(const Configuration& start) {
  Simulator sim(start);
  execute(sim, kMotions);
  return sim.snapshot();
}

TEST(Snapshot, SameSnapshotAndMotionsGiveBitIdenticalStates) {
  Simulator first(scene());
  first.advance(1.0);
  const Configuration mid = first.snapshot();
  const Configuration a = run(mid);
  const Configuration b = run(mid);
  EXPECT_EQ(a, b);  // exact double equality of every pose and velocity
  EXPECT_NE(a, mid);
}

// The scene pushed against the south wall, so that cube–wall and cube–cube contacts, bonds and
// magnets all act while it walks and turns.
Configuration crowded_scene() {
  Configuration c = scene();
  for (CubeState& cube : c.cubes) cube.pose.position.y() -= 8.6 * kR;
  return c;
}

// Plays `trajectory` from period `from` on, as play() does.
void play_from(Simulator& sim, const FieldTrajectory& trajectory, std::int64_t from) {
  for (std::int64_t k = from; k < trajectory.periods(); ++k) {
    sim.set_field(trajectory.during_period(k));
    sim.step();
  }
}

TEST(Snapshot, AReloadedSnapshotGoesOnExactlyAsTheWorldItCameFrom) {
  for (const Configuration& start : {scene(), crowded_scene()}) {
    Simulator probe(start);
    const FieldTrajectory trajectory =
        expand({PivotWalk{0.6, 2}, Rotate{2.5}, PivotWalk{-0.5, 2}, Wait{0.4}}, start.field,
               probe.params().trajectory_options());
    Simulator continuing(start);
    play_from(continuing, trajectory, 0);
    const Configuration end = continuing.snapshot();
    // Branch off at many points, mid-motion too: the fresh world must end where the one did.
    for (std::int64_t at = 1; at < trajectory.periods(); at += 37) {
      Simulator first(start);
      for (std::int64_t k = 0; k < at; ++k) {
        first.set_field(trajectory.during_period(k));
        first.step();
      }
      Simulator reloaded(first.snapshot());
      play_from(reloaded, trajectory, at);
      ASSERT_EQ(reloaded.snapshot(), end) << "branched at period " << at;
      ASSERT_EQ(reloaded.connections(), continuing.connections());
    }
    EXPECT_NE(end, start);
  }
}

TEST(Snapshot, BondCooldownsArePartOfTheSnapshot) {
  // Bonds too weak for pivoting: they break, and the pairs may not bond again for a while.
  SimParams weak;
  weak.bonds.break_force = 0.2;
  weak.bonds.break_torque = 0.2;
  weak.bonds.rebond_delay = 1.0;
  const Configuration start = scene();
  Simulator probe(start, weak);
  const FieldTrajectory walk = expand({PivotWalk{0.8, 3}}, start.field, probe.params().trajectory_options());
  Simulator sim(start, weak);
  std::int64_t k = 0;
  for (; k < walk.periods() && sim.snapshot().bond_cooldowns.empty(); ++k) {
    sim.set_field(walk.during_period(k));
    sim.step();
  }
  const Configuration mid = sim.snapshot();
  ASSERT_FALSE(mid.bond_cooldowns.empty()) << "no bond broke";
  EXPECT_GT(mid.bond_cooldowns.front().steps, 0);
  Simulator reloaded(mid, weak);
  play_from(sim, walk, k);
  play_from(reloaded, walk, k);
  EXPECT_EQ(reloaded.snapshot(), sim.snapshot());
  // Without its cooldowns the same poses rebond at once, and the future differs.
  Configuration forgetful = mid;
  forgetful.bond_cooldowns.clear();
  Simulator rebonded(forgetful, weak);
  play_from(rebonded, walk, k);
  EXPECT_NE(rebonded.snapshot(), sim.snapshot());
}

TEST(Snapshot, ThreadsDoNotChangeResults) {
  const Configuration start = scene();
  const Configuration alone = run(start);
  Configuration in_thread_1;
  Configuration in_thread_2;
  std::thread t1([&] { in_thread_1 = run(start); });
  std::thread t2([&] { in_thread_2 = run(start); });
  t1.join();
  t2.join();
  EXPECT_EQ(in_thread_1, alone);
  EXPECT_EQ(in_thread_2, alone);
}

TEST(Snapshot, JsonRoundTripIsExactAndReloadKeepsTheState) {
  Simulator sim(scene());
  execute(sim, {PivotWalk{0.4, 1}});
  const Configuration snap = sim.snapshot();
  ASSERT_TRUE(snap.cubes[0].velocity.has_value());
  const nlohmann::json j = to_json(snap);
  const Configuration back = configuration_from_json(JsonReader(j, "snapshot"));
  EXPECT_EQ(back, snap);
  // Loading the snapshot reproduces it (Box2D stores floats: the values survive exactly).
  EXPECT_EQ(Simulator(snap).snapshot(), snap);
  EXPECT_EQ(Simulator(snap).connections(), sim.connections());
  // Cooldowns survive the round trip too; bad ones are refused.
  Configuration cooling = snap;
  cooling.bond_cooldowns = {{0, 1, 5}, {1, 2, 12}};
  EXPECT_EQ(configuration_from_json(JsonReader(to_json(cooling), "snapshot")), cooling);
  nlohmann::json bad = to_json(cooling);
  bad["bond_cooldowns"][1]["b"] = 99;
  EXPECT_THROW(configuration_from_json(JsonReader(bad, "snapshot")), UserError);
  bad = to_json(cooling);
  bad["bond_cooldowns"][0]["steps"] = 0;
  EXPECT_THROW(configuration_from_json(JsonReader(bad, "snapshot")), UserError);
}

TEST(SimParams, JsonRoundTripAndStrictKeys) {
  SimParams p;
  p.magnet.nearest_pairs = 16;
  p.friction.rate = 7.5;
  const nlohmann::json j = to_json(p);
  const SimParams back = sim_params_from_json(JsonReader(j, "sim.json"));
  EXPECT_EQ(back.magnet.nearest_pairs, 16);
  EXPECT_EQ(back.friction.rate, 7.5);
  EXPECT_EQ(to_json(back), j);
  const nlohmann::json bad = {{"magnet", {{"strenght", 1.0}}}};
  try {
    sim_params_from_json(JsonReader(bad, "sim.json"));
    FAIL() << "accepted a misspelt key";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("sim.json: /magnet: unknown key \"strenght\""), std::string::npos) << e.what();
  }
  const nlohmann::json out_of_range = {{"magnet", {{"nearest_pairs", 17}}}};
  EXPECT_THROW(sim_params_from_json(JsonReader(out_of_range, "sim.json")), UserError);
  // Box2D's velocities overflow long before this (physics_test.cpp, "Limits").
  const nlohmann::json overflowing = {{"magnet", {{"strength", 1e200}}}};
  EXPECT_THROW(sim_params_from_json(JsonReader(overflowing, "sim.json")), UserError);
}

}  // namespace
}  // namespace mmc::sim
