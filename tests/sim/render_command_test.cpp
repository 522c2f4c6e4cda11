// `mmc render`: a PNG of a configuration file, and one clear line for bad input.

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/json_io.hpp"
#include "sim/render/picture.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"

namespace mmc::sim {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kDemo =
    std::filesystem::path(MMC_SOURCE_DIR) / "tools/examples/configurations/render_demo.json";

testing::ProcessResult mmc(std::vector<std::string> args) {
  args.insert(args.begin(), MMC_BINARY);
  return testing::run_process(args);
}

TEST(MmcRender, WritesAPictureOfTheRequestedWidth) {
  testing::TempDir dir;
  const auto png = dir.path() / "demo.png";
  const auto r = mmc({"render", "--config", kDemo.string(), "--png", png.string(), "--width", "1600",
                      "--highlight", "0,4"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr(png.string()));
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  const Configuration config = read_configuration_file(kDemo);
  const PictureLayout layout = layout_picture(config.workspace, 1600);
  EXPECT_EQ(image.size(), layout.size);
  // Inside every cube, between its magnets, is the colour of its type (cubes are about 40 px wide at
  // this width, enough to keep antialiased edges off the probed pixels).
  const PicturePalette colours;
  for (const CubeState& cube : config.cubes) {
    const cv::Point2d p = layout.world.to_pixel(cube.pose.to_world(Vec2(0.45, 0.45) * config.cube_radius));
    const Rgb expected = cube.type == CubeType::kRed ? colours.red_cube : colours.blue_cube;
    EXPECT_EQ(pixel_rgb(image, static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y))), expected);
  }
}

TEST(MmcRender, DrawsATracesFile) {
  testing::TempDir dir;
  const Configuration config = read_configuration_file(kDemo);
  const Vec2 start = config.cubes[0].pose.position;
  const Vec2 far = start + Vec2(0.004, -0.004);
  const auto traces = dir.path() / "traces.json";
  write_cube_traces_file(traces, {{{far, start}}});
  const auto png = dir.path() / "traced.png";
  const auto r = mmc({"render", "--config", kDemo.string(), "--png", png.string(), "--traces", traces.string(),
                      "--highlight", "0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat image = cv::imread(png.string(), cv::IMREAD_COLOR);
  const cv::Point2d mid = layout_picture(config.workspace, 1000).world.to_pixel((start + far) / 2.0);
  EXPECT_EQ(pixel_rgb(image, static_cast<int>(std::lround(mid.x)), static_cast<int>(std::lround(mid.y))),
            PicturePalette().highlight);
}

TEST(MmcRender, BadInputGivesOneClearLineAndExitTwo) {
  testing::TempDir dir;
  const auto png = (dir.path() / "x.png").string();
  const auto too_many = dir.path() / "too_many.json";
  write_cube_traces_file(too_many, {std::vector<std::vector<Vec2>>(11)});
  const auto bad_config = dir.path() / "bad.json";
  std::ofstream(bad_config) << R"({"workspace": {"width": 0.01, "height": 0.01}})";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"render", "--png", png}, "--config"},
      {{"render", "--config", kDemo.string()}, "--png"},
      {{"render", "--config", kDemo.string(), "--png", png, "--width", "50"}, "--width"},
      {{"render", "--config", kDemo.string(), "--png", png, "--highlight", "1,x"}, "--highlight"},
      {{"render", "--config", kDemo.string(), "--png", png, "--highlight", "10"}, "no cube 10"},
      {{"render", "--config", kDemo.string(), "--png", png, "--traces", too_many.string()}, "11 paths"},
      {{"render", "--config", kDemo.string(), "--png", (dir.path() / "x.jpg").string()}, ".png"},
      {{"render", "--config", kDemo.string(), "--png", (dir.path() / "no" / "x.png").string()}, "cannot write"},
      {{"render", "--config", bad_config.string(), "--png", png}, "bad.json"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = mmc(args);
    EXPECT_EQ(r.exit_code, 2) << message << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr(message));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(png));
  EXPECT_EQ(mmc({"render", "--help"}).exit_code, 0);
}

}  // namespace
}  // namespace mmc::sim
