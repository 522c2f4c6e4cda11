// `mmc simulate` end to end: motions in, final configuration out.

#include <filesystem>
#include <fstream>
#include <functional>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/json_io.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"

namespace mmc {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kExamples = std::filesystem::path(MMC_SOURCE_DIR) / "tools/examples";

testing::ProcessResult mmc(std::vector<std::string> args) {
  args.insert(args.begin(), MMC_BINARY);
  return testing::run_process(args);
}

TEST(MmcSimulate, RunsMotionsAndWritesTheFinalConfiguration) {
  testing::TempDir dir;
  const auto out = dir.path() / "final.json";
  const auto config = kExamples / "configurations/two_cubes.json";
  const auto r = mmc({"simulate", "--config", config.string(), "--motions",
                      (kExamples / "motions/walk_and_turn.json").string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("2 structures"));
  const Configuration start = read_configuration_file(config);
  const Configuration final_state = read_configuration_file(out);
  ASSERT_EQ(final_state.cubes.size(), start.cubes.size());
  for (std::size_t i = 0; i < start.cubes.size(); ++i) {
    EXPECT_EQ(final_state.cubes[i].type, start.cubes[i].type);  // order is identity
    EXPECT_GT((final_state.cubes[i].pose.position - start.cubes[i].pose.position).norm(), 1e-3);
  }
  EXPECT_NEAR(final_state.field.azimuth, 1.5707963267948966, 1e-12);
  // Deterministic: a second run writes the same file.
  const auto again = dir.path() / "again.json";
  mmc({"simulate", "--config", config.string(), "--motions", (kExamples / "motions/walk_and_turn.json").string(),
       "--out", again.string()});
  EXPECT_EQ(read_configuration_file(again), final_state);
}

TEST(MmcSimulate, BadMotionsAndParamsAreUsageErrors) {
  testing::TempDir dir;
  const auto motions = dir.path() / "m.json";
  std::ofstream(motions) << R"({"motions": [{"rotate": "fast"}]})";
  const auto r = mmc({"simulate", "--config", (kExamples / "configurations/two_cubes.json").string(), "--motions",
                      motions.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("m.json: /motions/0/rotate: expected a number"));
  const auto params = dir.path() / "p.json";
  std::ofstream(params) << R"({"friction": {"rate": -1}})";
  const auto q = mmc({"simulate", "--config", (kExamples / "configurations/two_cubes.json").string(), "--motions",
                      (kExamples / "motions/walk_and_turn.json").string(), "--params", params.string()});
  EXPECT_EQ(q.exit_code, 2);
  EXPECT_THAT(q.err, HasSubstr("p.json: /friction/rate"));
  EXPECT_EQ(mmc({"simulate", "--motions", motions.string()}).exit_code, 2);  // --config missing
}

// Finite but absurd values once reached Box2D's assertions (exit 134) or ran for hours; each is
// now refused by the reader with its range, exit 2.
TEST(MmcSimulate, AbsurdValuesAreRefusedWithTheirRangeNotCrashedOn) {
  testing::TempDir dir;
  const nlohmann::json two = nlohmann::json::parse(std::ifstream(kExamples / "configurations/two_cubes.json"));
  const auto with = [&](const char* name, const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json doc = two;
    edit(doc);
    const auto path = dir.path() / name;
    std::ofstream(path) << doc.dump();
    return path.string();
  };
  const std::string walk = (kExamples / "motions/walk_and_turn.json").string();
  const std::vector<std::pair<std::string, std::string>> configs = {
      {with("theta.json", [](auto& d) { d["cubes"][0]["theta"] = 1e308; }), "/cubes/0/theta: expected a number from"},
      {with("vx.json", [](auto& d) { d["cubes"][0]["vx"] = 1e308; }), "/cubes/0/vx: expected a number from"},
      {with("radius.json", [](auto& d) { d["cube_radius"] = 1e-300; }), "/cube_radius: expected a number from 1e-05 to 0.1 m"},
  };
  for (const auto& [config, error] : configs) {
    const auto r = mmc({"simulate", "--config", config, "--motions", walk});
    EXPECT_EQ(r.exit_code, 2) << config;
    EXPECT_THAT(r.err, HasSubstr(error));
  }
  const std::string config = (kExamples / "configurations/two_cubes.json").string();
  for (const auto& [motion, error] : std::vector<std::pair<std::string, std::string>>{
           {R"({"wait": 1e6})", "/motions/0/wait: expected a number from 0 to 3600 s"},
           {R"({"wait": 1e308})", "/motions/0/wait: expected a number from 0 to 3600 s"},
           {R"({"rotate": 1e6})", "/motions/0/rotate: expected a number from -10000 to 10000 rad"},
           {R"({"pivot_walk": {"alpha": 0.5, "cycles": 2147483647}})", "cycles must be from 1 to 1000"}}) {
    const auto motions = dir.path() / "m.json";
    std::ofstream(motions) << R"({"motions": [)" << motion << "]}";
    const auto r = mmc({"simulate", "--config", config, "--motions", motions.string()});
    EXPECT_EQ(r.exit_code, 2) << motion;
    EXPECT_THAT(r.err, HasSubstr(error));
  }
  const auto params = dir.path() / "p.json";
  std::ofstream(params) << R"({"time_step": 1e-300})";
  const auto q = mmc({"simulate", "--config", config, "--motions", walk, "--params", params.string()});
  EXPECT_EQ(q.exit_code, 2);
  EXPECT_THAT(q.err, HasSubstr("/time_step: expected a number from 0.0001 to 0.1 s"));
}

// A plan file replays as the coils play it: from the plan's start, every step exact, the
// final state the plan's own.
TEST(MmcSimulate, ReplaysAPlanFileStepByStepAndSaysWhereItDeparts) {
  testing::TempDir dir;
  const auto plan_file = dir.path() / "plan.json";
  const auto made = mmc({"plan", "--target", (kExamples / "targets/l_tetromino.json").string(), "--random-config", "2",
                         "--workspace", "30x30", "--out", plan_file.string(), "--quiet"});
  ASSERT_EQ(made.exit_code, 0) << made.err;
  const auto out = dir.path() / "final.json";
  const auto r = mmc({"simulate", "--motions", plan_file.string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_THAT(r.out, HasSubstr("step 3/3"));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("departed")));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("not bit for bit")));
  nlohmann::json plan = read_json_file(plan_file);
  EXPECT_EQ(read_configuration_file(out), configuration_from_json(JsonReader(plan["final"], "plan")));
  // The same plan from its start given as --config: the same replay.
  const auto start = dir.path() / "start.json";
  write_json_file(start, plan["start"]);
  EXPECT_EQ(mmc({"simulate", "--config", start.string(), "--motions", plan_file.string()}).out, r.out);
  // A plan whose last step claims another end departs there, and the exit code says so.
  nlohmann::json lying = plan;
  nlohmann::json& last = lying["local_plans"].back();
  last["final"] = lying["local_plans"][lying["local_plans"].size() - 2]["final"];
  const auto lying_file = dir.path() / "lying.json";
  write_json_file(lying_file, lying);
  const auto l = mmc({"simulate", "--motions", lying_file.string()});
  EXPECT_EQ(l.exit_code, 1);
  EXPECT_THAT(l.out, HasSubstr("step 3/3 (cube"));
  EXPECT_THAT(l.out, HasSubstr("departed: expected"));
  // Motions that are not the local plans' in order are refused, and so is --settle on a plan.
  nlohmann::json shuffled = plan;
  shuffled["motions"].erase(shuffled["motions"].begin());
  write_json_file(lying_file, shuffled);
  const auto s = mmc({"simulate", "--motions", lying_file.string()});
  EXPECT_EQ(s.exit_code, 2);
  EXPECT_THAT(s.err, HasSubstr("not its settling wait and local plans in order"));
  EXPECT_EQ(mmc({"simulate", "--motions", plan_file.string(), "--settle"}).exit_code, 2);
}

TEST(MmcSimulate, PlaysMotionsExactlyUnlessAskedToSettle) {
  // Without --settle nothing is added: the executed motions are the file's. With it, a wait
  // follows every rotation, as the planner runs motions.
  const auto config = (kExamples / "configurations/two_cubes.json").string();
  const auto motions = (kExamples / "motions/walk_and_turn.json").string();
  const auto exact = mmc({"simulate", "--config", config, "--motions", motions, "--json"});
  const auto settled = mmc({"simulate", "--config", config, "--motions", motions, "--json", "--settle"});
  ASSERT_EQ(exact.exit_code, 0) << exact.err;
  ASSERT_EQ(settled.exit_code, 0) << settled.err;
  const nlohmann::json file = read_json_file(motions);
  const nlohmann::json a = nlohmann::json::parse(exact.out);
  const nlohmann::json b = nlohmann::json::parse(settled.out);
  EXPECT_EQ(a["executed"], file["motions"]);
  EXPECT_GT(b["executed"].size(), a["executed"].size());
  EXPECT_GT(b["simulated_s"].get<double>(), a["simulated_s"].get<double>());
}

}  // namespace
}  // namespace mmc
