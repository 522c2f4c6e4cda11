#pragma once
// Reading pictures back in tests: the colour at a world point, and where two pictures differ.

#include <cmath>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/render/picture.hpp"

namespace mmc::sim {

struct PictureProbe {
  const cv::Mat& image;
  PictureLayout layout;

  /// The colour of the pixel nearest to world point `p`.
  Rgb at(const Vec2& p) const {
    const cv::Point2d px = layout.world.to_pixel(p);
    return pixel_rgb(image, static_cast<int>(std::lround(px.x)), static_cast<int>(std::lround(px.y)));
  }
};

struct PictureDifference {
  int pixels = 0;  // how many pixels differ in any channel
  cv::Rect box;    // their bounding box
};

inline PictureDifference difference(const cv::Mat& a, const cv::Mat& b) {
  cv::Mat diff;
  cv::absdiff(a, b, diff);
  cv::Mat grey;
  cv::transform(diff, grey, cv::Matx13f(1, 1, 1));
  cv::Mat changed = grey > 0;
  std::vector<cv::Point> points;
  cv::findNonZero(changed, points);
  return {static_cast<int>(points.size()), points.empty() ? cv::Rect() : cv::boundingRect(points)};
}

}  // namespace mmc::sim
