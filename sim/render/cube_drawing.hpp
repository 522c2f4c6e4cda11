#pragma once
// One cube as pictures show it: a square in its type's colour, outlined, with its four
// magnets at their faces (white: north pole out, black: south pole out; letters when there
// is room) and optionally its index. Used for the workspace and for the legend, so both look
// the same.

#include <opencv2/core.hpp>

#include "core/cube.hpp"
#include "sim/render/picture.hpp"

namespace mmc::sim {

struct CubeGlyph {
  cv::Point2d centre;    // px
  double radius = 10.0;  // half the edge, px
  double theta = 0.0;    // world heading, rad (counter-clockwise; the image flips y)
  CubeType type = CubeType::kRed;
  int label = -1;        // the cube index to print, or −1
};

/// The glyph's body and outline colours from the palette.
Rgb cube_fill(CubeType type, const PicturePalette& palette);
Rgb cube_outline(CubeType type, const PicturePalette& palette);

/// The pixel direction of a world direction (y flipped).
inline cv::Point2d image_direction(const Vec2& world) { return {world.x(), -world.y()}; }

void draw_cube(cv::Mat& image, const CubeGlyph& cube, const PictureOptions& options);

}  // namespace mmc::sim
