// Cube paths for traces: accumulation and the traces JSON file.

#include "sim/render/cube_traces.hpp"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/temp_dir.hpp"

namespace mmc::sim {
namespace {

using ::testing::HasSubstr;

Configuration two_cubes(Vec2 a, Vec2 b) {
  Configuration c;
  c.workspace = {0.01, 0.01};
  c.cube_radius = 0.0005;
  c.cubes = {{CubeType::kRed, {a, 0.0}, std::nullopt}, {CubeType::kBlue, {b, 0.0}, std::nullopt}};
  return c;
}

TEST(CubeTraces, AppendKeepsPointsAtLeastTheSpacingApart) {
  CubeTraces traces;
  traces.append(two_cubes({0.001, 0.001}, {0.005, 0.005}), 0.0002);
  traces.append(two_cubes({0.0011, 0.001}, {0.005, 0.005}), 0.0002);  // both moved too little
  traces.append(two_cubes({0.0013, 0.001}, {0.005, 0.0048}), 0.0002);  // both moved enough
  ASSERT_EQ(traces.paths.size(), 2u);
  EXPECT_EQ(traces.paths[0], (std::vector<Vec2>{{0.001, 0.001}, {0.0013, 0.001}}));
  EXPECT_EQ(traces.paths[1], (std::vector<Vec2>{{0.005, 0.005}, {0.005, 0.0048}}));

  Configuration one = two_cubes({0.001, 0.001}, {0.005, 0.005});
  one.cubes.pop_back();
  EXPECT_THROW(traces.append(one, 0.0002), std::invalid_argument);
}

TEST(CubeTraces, JsonRoundTripIsExact) {
  testing::TempDir dir;
  const CubeTraces traces{{{{0.1 / 3.0, 1e-7}, {0.002, 0.0031}}, {}, {{0.004, 0.004}}}};
  const auto path = dir.path() / "traces.json";
  write_cube_traces_file(path, traces);
  EXPECT_EQ(read_cube_traces_file(path), traces);
}

TEST(CubeTraces, BadFilesNameTheFileAndThePlace) {
  testing::TempDir dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"traces": [[[0.1, 0.2], [0.3]]]})", "/traces/0/1"},
      {R"({"traces": [[[0.1, "x"]]]})", "/traces/0/0/1"},
      {R"({"paths": []})", "missing required key \"traces\""},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto path = dir.path() / ("bad" + std::to_string(i) + ".json");
    std::ofstream(path) << cases[i].first;
    try {
      read_cube_traces_file(path);
      ADD_FAILURE() << cases[i].first << " was accepted";
    } catch (const UserError& e) {
      EXPECT_THAT(e.what(), HasSubstr(path.string()));
      EXPECT_THAT(e.what(), HasSubstr(cases[i].second));
    }
  }
}

}  // namespace
}  // namespace mmc::sim
