// `mmc connect` and `mmc plan` end to end: plan files, pictures and videos.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "core/json_io.hpp"
#include "core/structures.hpp"
#include "tests/support/mmc_command.hpp"
#include "tests/support/temp_dir.hpp"

namespace mmc {
namespace {

using ::testing::HasSubstr;
using testing::run_mmc;

const std::filesystem::path kExamples = std::filesystem::path(MMC_SOURCE_DIR) / "tools/examples";

nlohmann::json read_json(const std::filesystem::path& p) { return read_json_file(p); }

int video_frames(const std::filesystem::path& p) {
  cv::VideoCapture video(p.string());
  int frames = 0;
  for (cv::Mat frame; video.read(frame);) ++frames;
  return frames;
}

TEST(MmcConnect, JoinsTheExamplePairAndWritesPlanPictureAndVideo) {
  testing::TempDir dir;
  const auto config = kExamples / "configurations/two_cubes.json";
  const auto r = run_mmc({"connect", "--config", config.string(), "--a", "0:E", "--b", "1:W", "--out",
                          (dir.path() / "plan.json").string(), "--png", (dir.path() / "final.png").string(), "--video",
                          (dir.path() / "plan.mp4").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("success"));
  const nlohmann::json plan = read_json(dir.path() / "plan.json");
  for (const char* key : {"success", "failure", "cost", "planning_time_s", "motions", "final"}) EXPECT_TRUE(plan.contains(key)) << key;
  EXPECT_EQ(plan["success"], true);
  EXPECT_TRUE(plan["failure"].is_null());
  const Configuration final_state = configuration_from_json(JsonReader(plan["final"], "plan.json"));
  const auto connections = find_connections(final_state);
  EXPECT_NE(std::find(connections.begin(), connections.end(), Connection{0, Face::kEast, 1}), connections.end());
  EXPECT_EQ(cv::imread((dir.path() / "final.png").string()).cols, 1000);
  EXPECT_GT(video_frames(dir.path() / "plan.mp4"), 30);
}

TEST(MmcConnect, ImpossibleJoinsAndBadFacesAreReported) {
  const auto config = (kExamples / "configurations/two_cubes.json").string();
  const auto north = run_mmc({"connect", "--config", config, "--a", "0:N", "--b", "1:N"});
  EXPECT_EQ(north.exit_code, 1);
  EXPECT_THAT(north.out, HasSubstr("impossible: faces not opposite"));
  EXPECT_EQ(run_mmc({"connect", "--config", config, "--a", "0:X", "--b", "1:W"}).exit_code, 2);
  const auto range = run_mmc({"connect", "--config", config, "--a", "5:E", "--b", "1:W"});
  EXPECT_EQ(range.exit_code, 2);
  EXPECT_THAT(range.err, HasSubstr("names cube 5, but the configuration has 2 cubes"));
  const auto same = run_mmc({"connect", "--config", config, "--a", "0:E", "--b", "0:W"});
  EXPECT_EQ(same.exit_code, 2);
  EXPECT_THAT(same.err, HasSubstr("name the same cube, 0"));
}

TEST(MmcPlan, AssemblesTheReadmeExampleEndToEnd) {
  testing::TempDir dir;
  const auto r = run_mmc({"plan", "--target", (kExamples / "targets/l_tetromino.json").string(), "--random-config", "3",
                          "--workspace", "50x50", "--out", (dir.path() / "plan.json").string(), "--png",
                          (dir.path() / "final.png").string(), "--video", (dir.path() / "plan.mp4").string(),
                          "--speedup", "16"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json plan = read_json(dir.path() / "plan.json");
  for (const char* key : {"success", "failure", "planning_time_s", "cost", "n_local", "n_config", "n_plan_stack",
                          "motions", "local_plans", "final"}) {
    EXPECT_TRUE(plan.contains(key)) << key;
  }
  EXPECT_EQ(plan["success"], true);
  // At most three joins; fewer when magnets join two structures on the way.
  EXPECT_GE(plan["n_plan_stack"].get<int>(), 1);
  EXPECT_LE(plan["n_plan_stack"].get<int>(), 3);
  EXPECT_EQ(plan["local_plans"].size(), plan["n_plan_stack"].get<std::size_t>());
  const Configuration final_state = configuration_from_json(JsonReader(plan["final"], "plan.json"));
  const Target target = read_target_file(kExamples / "targets/l_tetromino.json");
  EXPECT_TRUE(shapes_of(find_structures(final_state)).contains(target.shape));
  EXPECT_GT(video_frames(dir.path() / "plan.mp4"), 30);
  EXPECT_FALSE(plan["motions"].empty());
}

// --timeout covers building the target's assembly graph: an 8x8 checkerboard's ran on past
// --timeout 2 until memory ran out (a 5x5 one's reaches the edge cap after 15 s). Past the
// deadline (1 ns: over before the build's first look at the clock) the plan fails with "time
// limit", exit 1 as any unsolved instance, and the plan file says how far the graph got.
TEST(MmcPlan, TheTimeoutCoversBuildingTheAssemblyGraph) {
  testing::TempDir dir;
  const auto target = dir.path() / "board.json";
  ASSERT_EQ(run_mmc({"generate", "shape", "5x5", "--colouring", "checkerboard", "--out", target.string()}).exit_code, 0);
  const auto r = run_mmc({"plan", "--target", target.string(), "--random-config", "1", "--workspace", "60x60",
                          "--timeout", "1e-9", "--out", (dir.path() / "plan.json").string()});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_THAT(r.out, HasSubstr("failure: time limit  25 cubes"));
  const nlohmann::json plan = read_json(dir.path() / "plan.json");
  EXPECT_EQ(plan["failure"], "time limit");
  EXPECT_LT(plan["tcsa"]["edges"].get<long long>(), 4096);  // the whole graph has over 20 million
}

TEST(MmcPlan, UsageErrors) {
  const auto target = (kExamples / "targets/l_tetromino.json").string();
  EXPECT_EQ(run_mmc({"plan", "--target", target}).exit_code, 2);  // neither --config nor --random-config
  EXPECT_THAT(run_mmc({"plan", "--target", target, "--random-config", "1", "--strategy", "fastest"}).err,
              HasSubstr("unknown --strategy \"fastest\""));
  EXPECT_EQ(run_mmc({"plan", "--target", target, "--random-config", "1", "--workspace", "50"}).exit_code, 2);
  // Values a configuration file could not hold, a limit past what the clock can count, a list
  // that is not numbers: refused before planning, naming the option.
  const auto err = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {"plan", "--target", target, "--random-config", "1", "--replays", "0"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_mmc(args);
    EXPECT_EQ(r.exit_code, 2) << r.out;
    return r.err;
  };
  EXPECT_THAT(err({"--workspace", "20000x20000"}), HasSubstr("--workspace: expected WIDTHxHEIGHT with positive numbers up to 10000"));
  EXPECT_THAT(err({"--cube-radius", "1"}), HasSubstr("--cube-radius must be within"));
  EXPECT_THAT(err({"--timeout", "1e10"}), HasSubstr("--timeout must be within"));
  EXPECT_THAT(err({"--open-loop", "abc"}), HasSubstr("--open-loop"));
  EXPECT_THAT(err({"--speedup", "1e-300"}), HasSubstr("--speedup must be within"));
}

TEST(MmcPlan, AnInvalidTargetIsNamedAsSuch) {
  const testing::TempDir dir;
  const auto target = dir.path() / "rr.json";
  std::ofstream(target) << R"({"cubes": [{"x": 0, "y": 0, "type": "red"}, {"x": 1, "y": 0, "type": "red"}]})";
  const auto r = run_mmc({"plan", "--target", target.string(), "--random-config", "1", "--replays", "0"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_THAT(r.out, HasSubstr("the target is not a valid polyomino"));
}

}  // namespace
}  // namespace mmc
