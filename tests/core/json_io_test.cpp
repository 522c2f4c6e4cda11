#include "core/json_io.hpp"

#include <climits>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/support/shapes.hpp"
#include "tests/support/temp_dir.hpp"

namespace mmc {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

class JsonIo : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& name, const std::string& text) {
    const auto path = dir_.path() / name;
    std::ofstream(path) << text;
    return path;
  }
  // The message of the UserError that reading `text` as a target raises.
  std::string target_error(const std::string& text) { return error_of([&] { read_target_file(write("t.json", text)); }); }
  std::string config_error(const std::string& text) {
    return error_of([&] { read_configuration_file(write("c.json", text)); });
  }
  std::string motions_error(const std::string& text) {
    return error_of([&] { read_motions_file(write("m.json", text)); });
  }
  template <class F>
  static std::string error_of(F f) {
    try {
      f();
    } catch (const UserError& e) {
      return e.what();
    }
    return "(no error)";
  }

  mmc::testing::TempDir dir_;
};

const char* kConfigHead = R"({"workspace": {"width": 0.05, "height": 0.05}, "cube_radius": 0.001,
  "field": {"azimuth": 0.0, "elevation": "neutral"}, "cubes": )";

TEST_F(JsonIo, TargetErrorsNameFilePathAndProblem) {
  EXPECT_THAT(target_error(R"({"cubes": [{"x": 0, "y": 0, "type": "red"}], "colour": 1})"),
              AllOf(HasSubstr("t.json: /: "), HasSubstr("unknown key \"colour\"")));
  EXPECT_THAT(target_error(R"({"cubes": [{"x": 0, "y": 0}]})"),
              AllOf(HasSubstr("t.json: /cubes/0: "), HasSubstr("missing required key \"type\"")));
  EXPECT_THAT(target_error(R"({"cubes": [{"x": "1", "y": 0, "type": "red"}]})"),
              AllOf(HasSubstr("/cubes/0/x: "), HasSubstr("expected an integer, found a string")));
  EXPECT_THAT(target_error(R"({"cubes": [{"x": 0.5, "y": 0, "type": "red"}]})"),
              HasSubstr("/cubes/0/x: expected an integer"));
  EXPECT_THAT(target_error(R"({"cubes": [{"x": 0, "y": 0, "type": "green"}]})"),
              AllOf(HasSubstr("/cubes/0/type: "), HasSubstr("unknown cube type \"green\"")));
  EXPECT_THAT(target_error(R"({"cubes": [{"x": 0, "y": 0, "type": "red"}, {"x": 0, "y": 0, "type": "blue"}]})"),
              AllOf(HasSubstr("/cubes/1: "), HasSubstr("overlapping cells")));
  EXPECT_THAT(target_error(R"({"cubes": [{"x": 0, "y": 0, "type": "red"}, {"x": 2, "y": 0, "type": "blue"}]})"),
              AllOf(HasSubstr("/cubes: "), HasSubstr("not connected")));
  // The two ends of int's range are not neighbours, however x + 1 wraps.
  EXPECT_THAT(target_error(R"({"cubes": [{"x": 2147483647, "y": 0, "type": "red"}, {"x": -2147483648, "y": 0, "type": "blue"}]})"),
              AllOf(HasSubstr("/cubes/0/x: "), HasSubstr("must be within")));
  EXPECT_THROW(Polyomino({{{INT_MAX, 0}, CubeType::kRed}, {{INT_MIN, 0}, CubeType::kBlue}}), std::invalid_argument);
  EXPECT_THAT(target_error(R"({"cubes": []})"), HasSubstr("at least one cube"));
  EXPECT_THAT(target_error(R"({"cubes": {}})"), HasSubstr("/cubes: expected an array, found an object"));
  EXPECT_THAT(target_error(R"({"cubes": [)"), AllOf(HasSubstr("t.json: invalid JSON"), HasSubstr("line")));
  EXPECT_THAT(error_of([&] { read_target_file(dir_.path() / "missing.json"); }),
              AllOf(HasSubstr("missing.json: cannot open"), HasSubstr("No such file")));
  // A file that says two things, and a folder given for a file, are bad input, not internal errors.
  EXPECT_THAT(target_error(R"({"cubes": [{"x": 0, "y": 0, "type": "red", "type": "blue"}]})"),
              HasSubstr("t.json: invalid JSON: the key \"type\" appears twice in one object"));
  EXPECT_THAT(error_of([&] { read_target_file(dir_.path()); }), HasSubstr(": is a directory, not a JSON file"));
}

TEST_F(JsonIo, ConfigurationErrors) {
  const std::string cube = R"({"type": "red", "x": 0.01, "y": 0.01, "theta": 0})";
  EXPECT_EQ(config_error(kConfigHead + ("[" + cube + "]}")), "(no error)");
  EXPECT_THAT(config_error(kConfigHead + std::string(R"([{"type": "red", "x": 1e999, "y": 0.01, "theta": 0}]})")),
              AllOf(HasSubstr("c.json: invalid JSON"), HasSubstr("overflow")));
  // NaN has no JSON form; a writer that produced one wrote null.
  EXPECT_THAT(config_error(kConfigHead + std::string(R"([{"type": "red", "x": null, "y": 0.01, "theta": 0}]})")),
              AllOf(HasSubstr("/cubes/0/x: "), HasSubstr("expected a number, found null")));
  EXPECT_THAT(config_error(kConfigHead + std::string(R"([{"type": "red", "x": 0.0001, "y": 0.01, "theta": 0}]})")),
              AllOf(HasSubstr("/cubes/0: "), HasSubstr("not inside the walls")));
  EXPECT_THAT(config_error(kConfigHead + ("[" + cube + ", " + cube + "]}")),
              AllOf(HasSubstr("/cubes/1: "), HasSubstr("overlaps cube 0")));
  EXPECT_THAT(config_error(kConfigHead + std::string(R"([{"type": "red", "x": 0.01, "y": 0.01, "theta": 0, "spin": 1}]})")),
              HasSubstr("unknown key \"spin\""));
  EXPECT_THAT(config_error(R"({"workspace": {"width": -1, "height": 0.05}, "cube_radius": 0.001,
      "field": {"azimuth": 0, "elevation": "neutral"}, "cubes": []})"),
              HasSubstr("/workspace/width: expected a number from 0 to 10 m (10^4 cube radii), found -1"));
  EXPECT_THAT(config_error(R"({"workspace": {"width": 0.05, "height": 0.05}, "cube_radius": 0.001,
      "field": {"azimuth": 0, "elevation": "up"}, "cubes": []})"),
              AllOf(HasSubstr("/field/elevation: "), HasSubstr("unknown elevation \"up\"")));
  EXPECT_THAT(config_error(R"({"workspace": {"width": 0.05, "height": 0.05}, "cube_radius": 0.001, "cubes": []})"),
              HasSubstr("missing required key \"field\""));
}

TEST_F(JsonIo, MotionErrors) {
  EXPECT_THAT(motions_error(R"({"motions": [{"rotate": 1, "wait": 2}]})"), HasSubstr("/motions/0: "));
  EXPECT_THAT(motions_error(R"({"motions": [{"pivot_walk": {"alpha": 0.3, "cycles": 0}}]})"),
              HasSubstr("/motions/0/pivot_walk/cycles: cycles must be from 1 to 1000"));
  EXPECT_THAT(motions_error(R"({"motions": [{"spin": 1}]})"), HasSubstr("unknown key \"spin\""));
  EXPECT_THAT(motions_error(R"({"motions": [{"wait": -1}]})"), HasSubstr("/motions/0/wait: "));
  EXPECT_THAT(motions_error(R"({"motions": [{"elevation": "sideways"}]})"), HasSubstr("unknown elevation"));
}

TEST_F(JsonIo, TargetRoundTripIsExact) {
  const Target t{testing::shape_from_rows({"RB.", ".RB", "..R"}), "stairs"};
  const auto path = dir_.path() / "out.json";
  write_json_file(path, to_json(t));
  EXPECT_EQ(read_target_file(path), t);
}

TEST_F(JsonIo, ConfigurationRoundTripIsExactBitForBit) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Configuration c;
  c.workspace = {0.1 + u(rng) * 1e-3, 0.07 + u(rng) * 1e-3};
  c.cube_radius = 0.001 + u(rng) * 1e-6;
  c.field = {u(rng) * 7 - 3.5, Elevation::kSouthUp};
  for (int i = 0; i < 20; ++i) {
    CubeState s{i % 3 ? CubeType::kRed : CubeType::kBlue,
                {{0.005 + i * 0.004 + u(rng) * 1e-4, 0.01 + u(rng) * 0.05}, u(rng) * 6 - 3},
                std::nullopt};
    if (i % 2) s.velocity = Twist2{{u(rng) * 1e-3, -u(rng) * 1e-3}, u(rng) - 0.5};
    c.cubes.push_back(s);
  }
  const auto path = dir_.path() / "config.json";
  write_json_file(path, to_json(c));
  const Configuration back = read_configuration_file(path);
  EXPECT_EQ(back, c);
}

TEST_F(JsonIo, MotionsRoundTripIsExact) {
  const std::vector<Motion> m = {Rotate{0.1 + 1e-17}, PivotWalk{-0.6981317007977318, 7}, Wait{0.25},
                                 SetElevation{Elevation::kNorthUp}};
  const auto path = dir_.path() / "motions.json";
  write_json_file(path, to_json(m));
  EXPECT_EQ(read_motions_file(path), m);
}

TEST_F(JsonIo, FailedWriteLeavesNoFileBehind) {
  const auto path = dir_.path() / "no_such_dir" / "x.json";
  EXPECT_THROW(write_json_file(path, to_json(Polyomino::single(CubeType::kRed))), UserError);
  EXPECT_FALSE(std::filesystem::exists(path));
  // A folder or no name at all is said to be so, and the folder is left as it was.
  EXPECT_THAT(error_of([&] { write_json_file(dir_.path(), to_json(Polyomino::single(CubeType::kRed))); }),
              HasSubstr(": is a directory, not a file to write"));
  EXPECT_THAT(error_of([&] { write_json_file("", to_json(Polyomino::single(CubeType::kRed))); }), HasSubstr("needs a name"));
  EXPECT_TRUE(std::filesystem::is_directory(dir_.path()));
}

}  // namespace
}  // namespace mmc
