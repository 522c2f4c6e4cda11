#pragma once
// The one mapping from the workspace plane to picture pixels.
//
// The world frame has x east and y north in metres (docs/architecture.md, "Frames and conventions"); an image has x to the
// right and rows going down, in pixels. Every picture element (walls, cubes, traces, grid,
// scale bar) goes through this type, so they cannot disagree about where things are.
// Pixel coordinates are continuous, with the centre of pixel (col, row) at (col, row).

#include <opencv2/core/types.hpp>

#include "core/geometry.hpp"

namespace mmc::sim {

/// pixel = origin + pixels_per_metre · (x, −y): world y up becomes image rows down.
struct WorldToImage {
  double pixels_per_metre = 1.0;
  cv::Point2d origin;  // where the world origin (lower-left inner wall corner) lands

  cv::Point2d to_pixel(const Vec2& world) const {
    return {origin.x + pixels_per_metre * world.x(), origin.y - pixels_per_metre * world.y()};
  }
  Vec2 to_world(const cv::Point2d& pixel) const {
    return {(pixel.x - origin.x) / pixels_per_metre, (origin.y - pixel.y) / pixels_per_metre};
  }
  /// A length in the plane, in pixels.
  double to_pixels(double metres) const { return pixels_per_metre * metres; }
};

}  // namespace mmc::sim
