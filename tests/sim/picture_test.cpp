// Pictures of configurations: layout, colours where things must be, and PNG files.

#include "sim/render/picture.hpp"
#include "sim/render/png_encoder.hpp"

#include <cmath>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/image_size.hpp"
#include "tests/sim/picture_probe.hpp"
#include "tests/support/temp_dir.hpp"

namespace mmc::sim {
namespace {

using ::testing::HasSubstr;

constexpr double kR = 0.0005;  // cube radius, m

CubeState cube(CubeType type, double x_r, double y_r, double theta = 0.0) {
  return {type, {{x_r * kR, y_r * kR}, theta}, std::nullopt};
}

// A 20 x 10 r_C workspace: a red cube with a blue one on its north face (connected), two red
// cubes side by side east-west (touching, but same-type east-west faces repel), and a turned
// blue cube.
Configuration scene() {
  Configuration c;
  c.workspace = {20 * kR, 10 * kR};
  c.cube_radius = kR;
  c.cubes = {cube(CubeType::kRed, 4, 4), cube(CubeType::kBlue, 4, 6), cube(CubeType::kRed, 10, 4),
             cube(CubeType::kRed, 12, 4), cube(CubeType::kBlue, 16, 6, 0.5)};
  return c;
}

// A point given in cube `i`'s own frame (in cube radii), in the world.
Vec2 on_cube(const Configuration& c, int i, double east, double north) {
  return c.cubes[static_cast<std::size_t>(i)].pose.to_world(Vec2(east, north) * c.cube_radius);
}

TEST(PictureLayout, FitsTheRequestedWidthAndKeepsTheAspectRatio) {
  const PictureLayout l = layout_picture({0.02, 0.01}, 1000);
  EXPECT_EQ(l.size.width, 1000);
  EXPECT_GE(l.size.height, l.workspace.height);
  EXPECT_NEAR(l.workspace.width / l.workspace.height, 2.0, 1e-12);
  EXPECT_NEAR(l.world.pixels_per_metre * 0.02, l.workspace.width, 1e-9);
  // The world origin is the lower-left inner corner of the walls; north is up in the image.
  const cv::Point2d origin = l.world.to_pixel({0.0, 0.0});
  EXPECT_DOUBLE_EQ(origin.x, l.workspace.x);
  EXPECT_DOUBLE_EQ(origin.y, l.workspace.y + l.workspace.height);
  EXPECT_LT(l.world.to_pixel({0.0, 0.01}).y, origin.y);
  const Vec2 p(0.0123, 0.0047);
  EXPECT_NEAR((l.world.to_world(l.world.to_pixel(p)) - p).norm(), 0.0, 1e-15);
  // The workspace and the panel do not overlap and both are inside the image.
  EXPECT_LT(l.workspace.x + l.workspace.width + l.wall, l.panel.x);
  EXPECT_LE(l.scale.y + l.scale.height, l.size.height);
}

TEST(PictureLayout, TallWorkspacesAreCappedAndBadWidthsRejected) {
  const PictureLayout tall = layout_picture({0.01, 1.0}, 800);
  EXPECT_EQ(tall.size.width, 800);
  EXPECT_EQ(tall.size.height % 2, 0) << "video needs even sizes";
  EXPECT_EQ(layout_picture({0.0123, 0.0101}, 1001).size.height % 2, 0);
  EXPECT_LE(tall.workspace.height, 1.5 * 800 + 1e-9);
  EXPECT_THROW(layout_picture({0.01, 0.01}, kMinPictureWidth - 1), std::invalid_argument);
  EXPECT_THROW(layout_picture({0.01, 0.01}, kMaxPictureWidth + 1), std::invalid_argument);
  EXPECT_THROW(layout_picture({0.0, 0.01}, 1000), std::invalid_argument);
}

// At the widest, a tall workspace once gave a 8000x12000 picture; it stays within mmc's image
// limit.
TEST(PictureLayout, TheWidestPictureOfATallWorkspaceStaysWithinTheImageLimit) {
  const PictureLayout tall = layout_picture({0.01, 1.0}, kMaxPictureWidth);
  EXPECT_EQ(tall.size.width, kMaxPictureWidth);
  EXPECT_LE(tall.size.height, kMaxImageSide);
  EXPECT_GT(tall.size.height, kMaxImageSide - 2);
  EXPECT_LE(tall.scale.y + tall.scale.height, tall.size.height);
}

TEST(PictureLayout, NiceLengthsAreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(nice_length_at_least(0.0013), 0.002);
  EXPECT_DOUBLE_EQ(nice_length_at_least(0.002), 0.002);
  EXPECT_DOUBLE_EQ(nice_length_at_least(3.0), 5.0);
  EXPECT_DOUBLE_EQ(nice_length_at_least(7.0), 10.0);
  EXPECT_DOUBLE_EQ(nice_length_at_least(10.0), 10.0);
  EXPECT_THROW(nice_length_at_least(0.0), std::invalid_argument);
}

TEST(Picture, CubesWallsAndMagnetsHaveTheirColours) {
  const Configuration c = scene();
  const PictureOptions options;
  const PicturePalette& colours = options.palette;
  const cv::Mat image = render_picture(c, options);
  const PictureProbe probe(image, layout_picture(c.workspace, options.width));
  ASSERT_EQ(image.size(), probe.layout.size);
  ASSERT_EQ(image.type(), CV_8UC3);
  ASSERT_GT(probe.layout.world.to_pixels(kR), 20.0) << "the test needs cubes of some size";

  // Flat fills: deep inside a body (between the magnets and away from the index) the colour is
  // exact.
  for (const auto& [east, north] : {std::pair{0.45, 0.45}, {-0.45, 0.45}, {0.45, -0.45}, {-0.45, -0.45}}) {
    EXPECT_EQ(probe.at(on_cube(c, 0, east, north)), colours.red_cube);
    EXPECT_EQ(probe.at(on_cube(c, 1, east, north)), colours.blue_cube);
    EXPECT_EQ(probe.at(on_cube(c, 4, east, north)), colours.blue_cube) << "the turned cube";
  }
  // Magnets (beside the letter): east and west show N on red and S on blue; south always S.
  EXPECT_EQ(probe.at(on_cube(c, 0, 0.75, 0.2)), colours.north_pole);
  EXPECT_EQ(probe.at(on_cube(c, 0, -0.75, 0.2)), colours.north_pole);
  EXPECT_EQ(probe.at(on_cube(c, 0, 0.2, -0.75)), colours.south_pole);
  EXPECT_EQ(probe.at(on_cube(c, 1, 0.75, 0.2)), colours.south_pole);
  EXPECT_EQ(probe.at(on_cube(c, 1, 0.2, 0.75)), colours.north_pole);
  EXPECT_EQ(probe.at(on_cube(c, 4, 0.2, 0.75)), colours.north_pole) << "the turned cube";

  // Walls: the middle of each wall band, just outside the workspace.
  const double wall_m = probe.layout.wall / 2.0 / probe.layout.world.pixels_per_metre;
  const Workspace& ws = c.workspace;
  EXPECT_EQ(probe.at({-wall_m, ws.height / 2}), colours.wall);
  EXPECT_EQ(probe.at({ws.width + wall_m, ws.height / 2}), colours.wall);
  EXPECT_EQ(probe.at({ws.width / 2, -wall_m}), colours.wall);
  EXPECT_EQ(probe.at({ws.width / 2, ws.height + wall_m}), colours.wall);
  EXPECT_EQ(pixel_rgb(image, 1, 1), colours.background);
}

TEST(Picture, ConnectionsAreDrawnOnlyBetweenConnectedCubes) {
  const Configuration c = scene();
  const PictureOptions options;
  const cv::Mat image = render_picture(c, options);
  const PictureProbe probe(image, layout_picture(c.workspace, options.width));
  const auto middle = [&](int a, int b) {
    return (c.cubes[static_cast<std::size_t>(a)].pose.position + c.cubes[static_cast<std::size_t>(b)].pose.position) / 2.0;
  };
  // Red below blue: north-south faces attract.
  EXPECT_EQ(probe.at(middle(0, 1)), options.palette.connection);
  // Red beside red: touching, but not connected.
  EXPECT_NE(probe.at(middle(2, 3)), options.palette.connection);
  EXPECT_EQ(probe.at(middle(2, 3)), options.palette.red_outline);
}

TEST(Picture, TracesAndHighlightedCubes) {
  Configuration c = scene();
  PictureOverlay overlay;
  // Cube 2 came from the north-west; cube 0 (highlighted) from the east.
  overlay.traces.paths = {{{14 * kR, 8 * kR}, {6 * kR, 8 * kR}, {4 * kR, 4 * kR}},
                          {},
                          {{6 * kR, 2 * kR}, {10 * kR, 2 * kR}, {10 * kR, 4 * kR}}};
  overlay.highlighted_cubes = {0};
  const PictureOptions options;
  const cv::Mat image = render_picture(c, options, overlay);
  const PictureProbe probe(image, layout_picture(c.workspace, options.width));
  EXPECT_EQ(probe.at({10 * kR, 8 * kR}), options.palette.highlight);  // bold trace of cube 0
  EXPECT_EQ(probe.at({8 * kR, 2 * kR}), options.palette.red_trace);   // plain trace of cube 2
  EXPECT_EQ(probe.at(on_cube(c, 0, -1.3, 0.0)), options.palette.highlight);  // halo
  EXPECT_NE(probe.at(on_cube(c, 2, -1.3, 0.0)), options.palette.highlight);  // no halo
  // The body is still the cube's colour under the overlay.
  EXPECT_EQ(probe.at(on_cube(c, 0, 0.45, 0.45)), options.palette.red_cube);

  overlay.highlighted_cubes = {5};
  EXPECT_THROW(render_picture(c, options, overlay), std::invalid_argument);
  overlay.highlighted_cubes.clear();
  overlay.traces.paths.resize(6);
  EXPECT_THROW(render_picture(c, options, overlay), std::invalid_argument);
}

TEST(Picture, TheCompassNeedlePointsAlongTheFieldAzimuth) {
  Configuration c = scene();
  const PictureOptions options;
  const PictureLayout layout = layout_picture(c.workspace, options.width);
  const auto needle_at = [&](double azimuth, cv::Point2d direction) {
    c.field.azimuth = azimuth;
    const cv::Mat image = render_picture(c, options);
    const cv::Point2d p = layout.compass_centre + 0.6 * layout.compass_radius * direction;
    return pixel_rgb(image, static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
  };
  const cv::Point2d up(0, -1);
  const cv::Point2d left(-1, 0);
  // Azimuth 0: cube north faces point to world +y, up in the picture.
  EXPECT_EQ(needle_at(0.0, up), options.palette.field);
  EXPECT_NE(needle_at(0.0, left), options.palette.field);
  // A quarter turn counter-clockwise: west, left in the picture.
  EXPECT_EQ(needle_at(kPi / 2, left), options.palette.field);
  EXPECT_NE(needle_at(kPi / 2, up), options.palette.field);
}

TEST(Picture, ElevationAndTextChangeOnlyTheirOwnPanelSections) {
  Configuration c = scene();
  const PictureOptions options;
  const PictureLayout layout = layout_picture(c.workspace, options.width);
  const cv::Mat neutral = render_picture(c, options);
  for (const Elevation e : {Elevation::kSouthUp, Elevation::kNorthUp}) {
    c.field.elevation = e;
    const PictureDifference d = difference(neutral, render_picture(c, options));
    EXPECT_GT(d.pixels, 0) << to_string(e);
    EXPECT_TRUE(layout.elevation.contains(d.box.tl()) && layout.elevation.contains(d.box.br() - cv::Point(1, 1)))
        << to_string(e) << " changed " << d.box << " outside " << layout.elevation;
  }
  c.field.elevation = Elevation::kNeutral;
  const PictureOverlay overlay{{"plan.json", 12.5, "walk 3 x 20.0 deg", 1.25}, {}, {}};
  const PictureDifference d = difference(neutral, render_picture(c, options, overlay));
  EXPECT_GT(d.pixels, 0);
  EXPECT_TRUE(layout.text.contains(d.box.tl()) && layout.text.contains(d.box.br() - cv::Point(1, 1))) << d.box;
}

TEST(Picture, RenderingIsDeterministic) {
  const Configuration c = scene();
  EXPECT_EQ(difference(render_picture(c), render_picture(c)).pixels, 0);
}

TEST(Picture, PngFilesHoldThePicture) {
  testing::TempDir dir;
  const Configuration c = scene();
  PictureOptions options;
  options.width = 640;
  const cv::Mat image = render_picture(c, options);
  const auto path = dir.path() / "scene.png";
  write_png(path, image);
  const cv::Mat back = cv::imread(path.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back.cols, 640);
  EXPECT_EQ(back.size(), layout_picture(c.workspace, 640).size);
  EXPECT_EQ(difference(image, back).pixels, 0) << "PNG is lossless";
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "scene.png.tmp"));

  try {
    write_png(dir.path() / "scene.jpg", image);
    ADD_FAILURE() << "a .jpg name was accepted";
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr("scene.jpg"));
    EXPECT_THAT(e.what(), HasSubstr(".png"));
  }
  EXPECT_THROW(write_png(dir.path() / "missing" / "scene.png", image), UserError);
}

TEST(Picture, PngBytesDecodeToTheSameGreyBgrAndBgraPixelsAlsoFromAView) {
  cv::Mat bgr(30, 41, CV_8UC3);
  cv::randu(bgr, 0, 256);
  const cv::Mat view = bgr(cv::Rect(3, 2, 17, 11));  // not continuous: rows are strided
  ASSERT_FALSE(view.isContinuous());
  cv::Mat grey;
  cv::Mat bgra;
  cv::cvtColor(bgr, grey, cv::COLOR_BGR2GRAY);
  cv::cvtColor(bgr, bgra, cv::COLOR_BGR2BGRA);
  bgra.at<cv::Vec4b>(4, 5)[3] = 17;
  for (const cv::Mat& image : {bgr, view, grey, bgra}) {
    const std::vector<std::uint8_t> bytes = encode_png(image);
    const cv::Mat back = cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
    ASSERT_EQ(back.size(), image.size());
    ASSERT_EQ(back.type(), image.type());
    EXPECT_EQ(cv::norm(back, image, cv::NORM_INF), 0.0) << image.channels() << " channels";
  }
  EXPECT_THROW(encode_png(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(encode_png(cv::Mat(4, 4, CV_16UC1)), std::invalid_argument);
}

}  // namespace
}  // namespace mmc::sim
