// `mmc simulate` end to end: motions in, final configuration out.

#include <filesystem>
#include <fstream>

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

}  // namespace
}  // namespace mmc
