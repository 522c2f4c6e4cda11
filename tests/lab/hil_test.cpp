// The hardware-in-the-loop suite: instances, their labs, records, and a closed-loop run on a
// table that is not the model, judged by the simulator's truth.

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/json_io.hpp"
#include "tests/lab/test_lab.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/analysis/hil/hil_runner.hpp"
#include "tools/analysis/hil/hil_suite.hpp"
#include "planner/tcsa_graph.hpp"
#include "sim/simulator.hpp"
#include "tools/lab/config/lab_config.hpp"

namespace mmc::hil {
namespace {

using ::testing::HasSubstr;

std::filesystem::path example(const char* name) { return testing::example_lab_dir() / name; }

TEST(HilSuite, InstancesAreSeededBySizeAndSampleTheSameOnEveryProfile) {
  const auto all = hil_instances({example("sim_lab.json"), example("sim_lab_lab_like.json")}, {3, 4}, 2, 1);
  ASSERT_EQ(all.size(), 8u);
  EXPECT_EQ(all[0].key(), "hil/sim_lab/n=3/0/seed=1");
  EXPECT_EQ(all[7].key(), "hil/sim_lab_lab_like/n=4/1/seed=1");
  EXPECT_EQ(all[3].target.shape.size(), 4u);
  EXPECT_EQ(all[3].target.shape.count(CubeType::kRed), 2u);
  // The same instance whatever else is asked for; the same problem on another profile, another
  // for another sample.
  const auto one = hil_instances({example("sim_lab_lab_like.json")}, {4}, 2, 1);
  EXPECT_EQ(one[1], all[7]);
  EXPECT_EQ(all[3].seed, all[7].seed);
  EXPECT_EQ(all[3].target, all[7].target);
  EXPECT_NE(all[2].seed, all[3].seed);
  EXPECT_THROW(hil_instances({example("nothing.json")}, {3}, 1, 1), UserError);
  EXPECT_THROW(hil_instances({example("sim_lab.json")}, {1}, 1, 1), UserError);
}

TEST(HilSuite, AnInstanceLabHoldsTheTargetsCubesAndTheProfilesTable) {
  const testing::TempDir dir;
  const HilInstance i = hil_instances({example("sim_lab_lab_like.json")}, {5}, 1, 3).front();
  const lab::LabConfig lab = lab::read_lab_config(write_instance_lab(i, dir.path() / "lab"));
  std::vector<CubeType> wanted;
  for (const Cell& c : i.target.shape.cells()) wanted.push_back(c.type);
  EXPECT_EQ(lab.cube_types(), wanted);
  ASSERT_TRUE(lab.sim.has_value());
  // A start of the target's cubes that settles into a node of its assembly graph.
  const Configuration& start = std::get<Configuration>(lab.sim->initial);
  ASSERT_EQ(start.cubes.size(), 5u);
  sim::Simulator settling(start);
  settling.advance(3.0);
  EXPECT_TRUE(planner::TcsaGraph(i.target.shape).contains(settling.shapes()));
  EXPECT_EQ(lab.sim->scatter.magnet, 0.15);  // the profile's table, unchanged
  EXPECT_EQ(lab.sim->camera.errors.latency, 0.1);
}

// A stand-in for mmcd that writes the result.json a run ends with, stopped by `signal` (0: not).
std::filesystem::path fake_mmcd(const std::filesystem::path& dir, int signal) {
  const std::filesystem::path script = dir / ("mmcd-" + std::to_string(signal));
  std::ofstream(script) << "#!/bin/sh\n"
                           "while [ $# -gt 0 ]; do [ \"$1\" = --record ] && run=$2; shift; done\n"
                           "mkdir -p \"$run\"\n"
                           "echo '{\"format\": \"result/1\", \"assembled\": false, \"failure\": \"it gave up\", "
                           "\"stopped_by_signal\": " << signal << "}' > \"$run/result.json\"\n";
  std::filesystem::permissions(script, std::filesystem::perms::owner_all);
  return script;
}

TEST(HilRun, ARunStoppedFromOutsideIsNotRecordedSoThatResumingRunsItAgain) {
  const testing::TempDir dir;
  const std::vector<HilInstance> instances = hil_instances({example("sim_lab.json")}, {5}, 1, 1);
  const std::filesystem::path out = dir.path() / "hil.jsonl";
  HilSettings settings;
  settings.work_dir = dir.path() / "work";
  settings.mmcd = fake_mmcd(dir.path(), 15);
  const HilProgress stopped = run_hil(instances, out, 1, settings, {});
  EXPECT_EQ(stopped.interrupted, 1u);
  EXPECT_EQ(stopped.run, 0u);
  EXPECT_TRUE(read_hil_results(out).empty());
  settings.mmcd = fake_mmcd(dir.path(), 0);  // the resumed suite runs it again, to its end
  const HilProgress resumed = run_hil(instances, out, 1, settings, {});
  EXPECT_EQ(resumed.already_done, 0u);
  EXPECT_EQ(resumed.run, 1u);
  const std::vector<HilRecord> records = read_hil_results(out);
  ASSERT_EQ(records.size(), 1u);
  EXPECT_FALSE(records[0].assembled);
  EXPECT_EQ(records[0].failure, "it gave up");
}

TEST(HilRecord, RoundTripAndStrictReading) {
  HilRecord r;
  r.instance = hil_instances({example("sim_lab.json")}, {3}, 1, 1).front();
  r.timeout_s = 600;
  r.assembled = false;
  r.truth_structures = "1x[R] 1x[BR]";
  r.plans = 2;
  r.local_replans = 3;
  r.messages = 1234;
  r.exit_code = 1;
  r.failure = "the planner failed: time limit";
  const nlohmann::json j = nlohmann::json::parse(to_json(r).dump());
  EXPECT_TRUE(is_hil_record(j));
  HilRecord back = hil_record_from_json(JsonReader(j, "line"));
  back.instance.lab = r.instance.lab;  // not stored: the profile's name is
  EXPECT_EQ(back, r);
  nlohmann::json wrong = j;
  wrong["failure"] = nullptr;
  EXPECT_THROW(hil_record_from_json(JsonReader(wrong, "line")), UserError);
  wrong = j;
  wrong["key"] = "hil/other/n=3/0/seed=1";
  EXPECT_THROW(hil_record_from_json(JsonReader(wrong, "line")), UserError);
}

// A table whose field is turned 8° from what the coils are told: every open-loop walk goes
// off course. The loop must see it from the camera and plan the join again from the tracked
// state; the run is judged by the simulator's truth.
TEST(HilRun, ATableThatIsNotTheModelIsCorrectedByLocalReplansAndJudgedByTheTruth) {
  const testing::TempDir dir;
  nlohmann::json lab = read_json_file(example("sim_lab.json"));
  for (const char* key : {"vision", "coils"}) lab[key] = example(lab[key].get<std::string>().c_str()).string();
  lab["table"]["field"] = {{"azimuth_offset", 0.14}};
  const std::filesystem::path profile = dir.path() / "turned.json";
  std::ofstream(profile) << lab.dump(2);
  HilSettings settings;
  settings.mmcd = MMC_MMCD;
  settings.work_dir = dir.path() / "runs";
  settings.timeout_s = 300;
  settings.keep_runs = true;
  const HilInstance instance = hil_instances({profile}, {2}, 1, 2).front();
  const HilRecord r = run_hil_instance(instance, settings);
  EXPECT_TRUE(r.assembled) << r.failure << "; the true table holds " << r.truth_structures;
  EXPECT_GE(r.local_replans, 1);
  EXPECT_GT(r.messages, 100);
  EXPECT_EQ(r.exit_code, 0);
  // The results file of a run resumes: the same instance is not run again.
  const std::filesystem::path out = dir.path() / "hil.jsonl";
  std::ofstream(out) << to_json(r).dump() << "\n";
  const HilProgress again = run_hil({instance}, out, 1, settings);
  EXPECT_EQ(again.already_done, 1u);
  EXPECT_EQ(again.run, 0u);
  EXPECT_EQ(read_hil_results(out).size(), 1u);
}

}  // namespace
}  // namespace mmc::hil
