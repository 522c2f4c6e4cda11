#pragma once
// Antialiased drawing at sub-pixel precision on 8-bit BGR images, for the pictures.
//
// OpenCV's primitives take integer points; these take continuous pixel coordinates (as
// WorldToImage produces) and pass them on with fixed-point bits, so small cubes keep their
// exact shape and thin lines do not jump between pixels from frame to frame.
// Text is OpenCV's Hershey font: ASCII, plus "°" drawn as a small ring.

#include <cstdint>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

namespace mmc::sim {

struct Rgb {
  std::uint8_t r = 0;
  std::uint8_t g = 0;
  std::uint8_t b = 0;
  bool operator==(const Rgb&) const = default;
};

/// The colour as OpenCV's BGR scalar.
cv::Scalar to_bgr(Rgb colour);
/// A pixel of an 8-bit BGR image, as Rgb.
Rgb pixel_rgb(const cv::Mat& image, int col, int row);

/// Fills a convex polygon.
void fill_convex(cv::Mat& image, const std::vector<cv::Point2d>& corners, Rgb colour);
/// A polyline of `thickness` px (at least 1), closed or open.
void draw_polyline(cv::Mat& image, const std::vector<cv::Point2d>& points, Rgb colour,
                   double thickness, bool closed);
void draw_line(cv::Mat& image, cv::Point2d from, cv::Point2d to, Rgb colour, double thickness);
/// An arrow from `from` to `to` with a filled head `head` px long.
void draw_arrow(cv::Mat& image, cv::Point2d from, cv::Point2d to, Rgb colour, double thickness,
                double head);
void draw_circle(cv::Mat& image, cv::Point2d centre, double radius, Rgb colour, double thickness);
void fill_circle(cv::Mat& image, cv::Point2d centre, double radius, Rgb colour);

enum class TextAlign { kLeft, kCentre, kRight };

/// Text whose capital letters are `height` px tall, on the baseline through `anchor`, which is
/// the left end, the middle or the right end of the text as `align` says. `bold` doubles the
/// stroke. Bytes outside ASCII other than "°" are drawn as '?'.
void draw_text(cv::Mat& image, std::string_view text, cv::Point2d anchor, double height,
               Rgb colour, TextAlign align = TextAlign::kLeft, bool bold = false);
/// The width in px draw_text would give `text`.
double text_width(std::string_view text, double height, bool bold = false);

}  // namespace mmc::sim
