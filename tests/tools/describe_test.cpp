// `mmc describe` on the bundled example targets and on bad files.

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/version.hpp"
#include "tests/support/mmc_command.hpp"
#include "tests/support/temp_dir.hpp"

namespace mmc {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kExamples = testing::example_targets();
constexpr auto mmc = testing::run_mmc;

TEST(MmcDescribe, EveryExampleTargetIsDescribed) {
  int seen = 0;
  for (const auto& entry : std::filesystem::directory_iterator(kExamples)) {
    const auto r = mmc({"describe", entry.path().string()});
    EXPECT_EQ(r.exit_code, 0) << entry.path() << r.err;
    EXPECT_THAT(r.out, HasSubstr("pivot axis a"));
    EXPECT_TRUE(r.err.empty()) << r.err;
    ++seen;
  }
  EXPECT_GE(seen, 5);
}

TEST(MmcDescribe, JsonOutputOfTheLTetromino) {
  const auto r = mmc({"describe", (kExamples / "l_tetromino.json").string(), "--json", "--alpha", "40"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["cubes"], 4);
  EXPECT_EQ(j["red"], 2);
  EXPECT_EQ(j["blue"], 2);
  EXPECT_EQ(j["valid"], true);
  // Hand-checked in r_C: north pivot (0, 5), south pivot (1, −1), a = (−1, 6).
  EXPECT_DOUBLE_EQ(j["north_pivot"]["point"][0].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["north_pivot"]["point"][1].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(j["south_pivot"]["point"][0].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["pivot_axis"]["vector"][0].get<double>(), -1.0);
  EXPECT_DOUBLE_EQ(j["pivot_axis"]["vector"][1].get<double>(), 6.0);
  EXPECT_NEAR(j["walk"]["length"].get<double>(), 2 * std::sin(20 * M_PI / 180) * std::sqrt(37.0), 1e-12);
}

TEST(MmcDescribe, MetresWithACubeRadius) {
  const auto r = mmc({"describe", (kExamples / "domino.json").string(), "--json", "--cube-radius", "0.0005"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["unit"], "m");
  EXPECT_DOUBLE_EQ(j["pivot_axis"]["length"].get<double>(), 0.002);
}

TEST(MmcDescribe, BadFilesGiveOneClearLineAndExitTwo) {
  testing::TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"cubes": [{"x": 0, "y": 0, "type": "green"}]})", "unknown cube type \"green\""},
      {R"({"cubes": [{"x": 0, "y": 0, "type": "red"}], "extra": 1})", "unknown key \"extra\""},
      {R"({"cubes": [{"x": 0, "type": "red"}]})", "missing required key \"y\""},
      {R"({"cubes": [{"x": 0, "y": 0, "type": "red"}, {"x": 3, "y": 0, "type": "red"}]})", "not connected"},
      {R"({"cubes": [{"x": 0, "y": 0, "type": "red"}, {"x": 0, "y": 0, "type": "red"}]})", "overlapping"},
      {R"({"cubes": [{"x": 0, "y": 0, "type": "red"})", "invalid JSON"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto path = dir.path() / ("bad" + std::to_string(i) + ".json");
    std::ofstream(path) << cases[i].first;
    const auto r = mmc({"describe", path.string()});
    EXPECT_EQ(r.exit_code, 2) << cases[i].first;
    EXPECT_THAT(r.err, HasSubstr(path.string())) << r.err;
    EXPECT_THAT(r.err, HasSubstr(cases[i].second)) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.out.empty());
  }
  const auto missing = mmc({"describe", (dir.path() / "nope.json").string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("cannot open"));
}

TEST(MmcDescribe, InvalidTargetIsDescribedAsInvalid) {
  testing::TempDir dir;
  const auto path = dir.path() / "rr.json";
  std::ofstream(path) << R"({"cubes": [{"x": 0, "y": 0, "type": "red"}, {"x": 1, "y": 0, "type": "red"}]})";
  const auto r = mmc({"describe", path.string()});
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_THAT(r.out, HasSubstr("valid: no"));
}

TEST(MmcCommandLine, HelpVersionAndUsageErrors) {
  EXPECT_EQ(mmc({"--version"}).exit_code, 0);
  EXPECT_EQ(mmc({"--version"}).out, "mmc " + std::string(mmc_version()) + "\n");
  // The project version, and in a git checkout (as here) the commit it was built from.
  EXPECT_THAT(std::string(mmc_version()), ::testing::StartsWith("0.1.0+"));
  const auto help = mmc({"describe", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_THAT(help.out, HasSubstr("--alpha"));
  EXPECT_EQ(mmc({"frobnicate"}).exit_code, 2);
  const auto bad_flag = mmc({"describe", "x.json", "--bogus"});
  EXPECT_EQ(bad_flag.exit_code, 2);
  EXPECT_THAT(bad_flag.err, HasSubstr("unknown option --bogus"));
  EXPECT_EQ(mmc({"describe"}).exit_code, 2);
  EXPECT_EQ(mmc({"describe", (kExamples / "domino.json").string(), "--alpha", "abc"}).exit_code, 2);
}

}  // namespace
}  // namespace mmc
