#include "sim/render/cube_drawing.hpp"

#include <algorithm>
#include <string>

namespace mmc::sim {
namespace {

// Magnet size as fractions of r_C: half its depth (along the face normal), half its width.
constexpr double kMagnetHalfDepth = 0.17;
constexpr double kMagnetHalfWidth = 0.3;
// Smallest text that stays legible, px.
constexpr double kMinLetterHeight = 7.0;

}  // namespace

Rgb cube_fill(CubeType type, const PicturePalette& palette) {
  return type == CubeType::kRed ? palette.red_cube : palette.blue_cube;
}

Rgb cube_outline(CubeType type, const PicturePalette& palette) {
  return type == CubeType::kRed ? palette.red_outline : palette.blue_outline;
}

void draw_cube(cv::Mat& image, const CubeGlyph& cube, const PictureOptions& options) {
  const PicturePalette& palette = options.palette;
  const double r = cube.radius;
  const cv::Point2d east = image_direction(face_direction(Face::kEast, cube.theta));
  const cv::Point2d north = image_direction(face_direction(Face::kNorth, cube.theta));
  const auto at = [&](double e, double n) { return cube.centre + r * (e * east + n * north); };

  const std::vector<cv::Point2d> body = {at(-1, -1), at(1, -1), at(1, 1), at(-1, 1)};
  fill_convex(image, body, cube_fill(cube.type, palette));
  const double outline = std::max(1.0, 0.09 * r);
  draw_polyline(image, body, cube_outline(cube.type, palette), outline, true);

  // Magnets sit at r_M from the centre but never stick out of the outline.
  const double outer = std::min(options.magnet_ratio + kMagnetHalfDepth, 0.95);
  const double inner = std::max(outer - 2.0 * kMagnetHalfDepth, 0.05);
  const double letter = 0.26 * r;
  for (const Face face : kAllFaces) {
    const Vec2 n_local = face_normal(face);
    const Vec2 t_local = perp(n_local);
    const auto corner = [&](double depth, double side) {
      const Vec2 p = depth * n_local + side * t_local;
      return at(p.x(), p.y());
    };
    const std::vector<cv::Point2d> magnet = {
        corner(inner, -kMagnetHalfWidth), corner(outer, -kMagnetHalfWidth),
        corner(outer, kMagnetHalfWidth), corner(inner, kMagnetHalfWidth)};
    const bool north_out = magnet_pole(cube.type, face) == Pole::kNorth;
    fill_convex(image, magnet, north_out ? palette.north_pole : palette.south_pole);
    draw_polyline(image, magnet, palette.south_pole, std::max(1.0, 0.04 * r), true);
    if (letter >= kMinLetterHeight) {
      const cv::Point2d mid = at(0.5 * (inner + outer) * n_local.x(), 0.5 * (inner + outer) * n_local.y());
      draw_text(image, north_out ? "N" : "S", mid + cv::Point2d(0.0, letter / 2.0), letter,
                north_out ? palette.south_pole : palette.north_pole, TextAlign::kCentre);
    }
  }

  const double digits = 0.5 * r;
  if (cube.label >= 0 && digits >= kMinLetterHeight) {
    draw_text(image, std::to_string(cube.label), cube.centre + cv::Point2d(0.0, digits / 2.0),
              digits, palette.north_pole, TextAlign::kCentre);
  }
}

}  // namespace mmc::sim
