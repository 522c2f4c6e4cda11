#include "sim/render/antialiased_draw.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

namespace mmc::sim {
namespace {

constexpr int kShift = 4;  // fixed-point fraction bits handed to OpenCV
constexpr double kOne = 1 << kShift;
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr std::string_view kDegree = "\xC2\xB0";

cv::Point fixed(cv::Point2d p) {
  return {static_cast<int>(std::lround(p.x * kOne)), static_cast<int>(std::lround(p.y * kOne))};
}

std::vector<cv::Point> fixed(const std::vector<cv::Point2d>& points) {
  std::vector<cv::Point> out;
  out.reserve(points.size());
  for (const cv::Point2d& p : points) out.push_back(fixed(p));
  return out;
}

int stroke(double thickness) { return std::max(1, static_cast<int>(std::lround(thickness))); }

int text_stroke(double height, bool bold) {
  const int base = std::max(1, static_cast<int>(std::lround(height / 12.0)));
  return bold ? 2 * base : base;
}

double font_scale(double height, int thickness) {
  int baseline = 0;
  const cv::Size cap = cv::getTextSize("H", kFont, 1.0, thickness, &baseline);
  return height / std::max(1, cap.height - thickness);
}

// ASCII runs between degree signs; other non-ASCII bytes become '?'.
std::vector<std::string> runs_between_degrees(std::string_view text) {
  std::vector<std::string> runs(1);
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.substr(i, kDegree.size()) == kDegree) {
      runs.emplace_back();
      i += kDegree.size() - 1;
    } else {
      const auto c = static_cast<unsigned char>(text[i]);
      // Skip UTF-8 continuation bytes so one foreign character gives one '?'.
      if (c >= 0x80 && c < 0xC0) continue;
      runs.back() += c < 0x80 ? static_cast<char>(c) : '?';
    }
  }
  return runs;
}

double degree_advance(double height) { return 0.55 * height; }

double runs_width(const std::vector<std::string>& runs, double height, int thickness) {
  const double scale = font_scale(height, thickness);
  double width = degree_advance(height) * static_cast<double>(runs.size() - 1);
  for (const std::string& run : runs) {
    int baseline = 0;
    width += cv::getTextSize(run, kFont, scale, thickness, &baseline).width;
  }
  return width;
}

}  // namespace

cv::Scalar to_bgr(Rgb colour) { return {double(colour.b), double(colour.g), double(colour.r)}; }

Rgb pixel_rgb(const cv::Mat& image, int col, int row) {
  const auto& p = image.at<cv::Vec3b>(row, col);
  return {p[2], p[1], p[0]};
}

void fill_convex(cv::Mat& image, const std::vector<cv::Point2d>& corners, Rgb colour) {
  const std::vector<cv::Point> points = fixed(corners);
  cv::fillConvexPoly(image, points, to_bgr(colour), cv::LINE_AA, kShift);
}

void draw_polyline(cv::Mat& image, const std::vector<cv::Point2d>& points, Rgb colour,
                   double thickness, bool closed) {
  if (points.size() < 2) return;
  const std::vector<std::vector<cv::Point>> lines = {fixed(points)};
  cv::polylines(image, lines, closed, to_bgr(colour), stroke(thickness), cv::LINE_AA, kShift);
}

void draw_line(cv::Mat& image, cv::Point2d from, cv::Point2d to, Rgb colour, double thickness) {
  cv::line(image, fixed(from), fixed(to), to_bgr(colour), stroke(thickness), cv::LINE_AA, kShift);
}

void draw_arrow(cv::Mat& image, cv::Point2d from, cv::Point2d to, Rgb colour, double thickness,
                double head) {
  const cv::Point2d along = to - from;
  const double length = std::hypot(along.x, along.y);
  if (length <= 0.0) return;
  const cv::Point2d unit = along / length;
  const cv::Point2d side(-unit.y, unit.x);
  const cv::Point2d base = to - unit * head;
  draw_line(image, from, base, colour, thickness);
  fill_convex(image, {to, base + side * (0.45 * head), base - side * (0.45 * head)}, colour);
}

void draw_circle(cv::Mat& image, cv::Point2d centre, double radius, Rgb colour, double thickness) {
  cv::circle(image, fixed(centre), static_cast<int>(std::lround(radius * kOne)), to_bgr(colour),
             stroke(thickness), cv::LINE_AA, kShift);
}

void fill_circle(cv::Mat& image, cv::Point2d centre, double radius, Rgb colour) {
  cv::circle(image, fixed(centre), static_cast<int>(std::lround(radius * kOne)), to_bgr(colour),
             cv::FILLED, cv::LINE_AA, kShift);
}

double text_width(std::string_view text, double height, bool bold) {
  return runs_width(runs_between_degrees(text), height, text_stroke(height, bold));
}

void draw_text(cv::Mat& image, std::string_view text, cv::Point2d anchor, double height,
               Rgb colour, TextAlign align, bool bold) {
  const int thickness = text_stroke(height, bold);
  const double scale = font_scale(height, thickness);
  const std::vector<std::string> runs = runs_between_degrees(text);
  double x = anchor.x;
  if (align != TextAlign::kLeft) {
    const double width = runs_width(runs, height, thickness);
    x -= align == TextAlign::kCentre ? width / 2.0 : width;
  }
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (k > 0) {
      const double ring = 0.16 * height;
      draw_circle(image, {x + 0.22 * height, anchor.y - height + ring}, ring, colour,
                  std::max(1.0, thickness * 0.8));
      x += degree_advance(height);
    }
    cv::putText(image, runs[k], {static_cast<int>(std::lround(x)), static_cast<int>(std::lround(anchor.y))},
                kFont, scale, to_bgr(colour), thickness, cv::LINE_AA);
    int baseline = 0;
    x += cv::getTextSize(runs[k], kFont, scale, thickness, &baseline).width;
  }
}

}  // namespace mmc::sim
