#include "tools/analysis/report/chart_canvas.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <opencv2/core.hpp>

#include "tools/analysis/report/svg_text.hpp"

namespace mmc::tools {
namespace {

constexpr sim::Rgb kWhite{255, 255, 255};
// Dashes and gaps of a dashed line, px.
constexpr double kDash = 8.0;
constexpr double kDashGap = 5.0;
// An SVG font size whose capitals are `height` px tall (sans-serif capitals are ~0.72 em).
double font_size(double height) { return height / 0.72; }

std::string colour_text(sim::Rgb c) { return fmt::format("#{:02x}{:02x}{:02x}", c.r, c.g, c.b); }

std::string points_text(const std::vector<cv::Point2d>& corners) {
  std::string out;
  for (const cv::Point2d& p : corners) out += fmt::format("{}{:.1f},{:.1f}", out.empty() ? "" : " ", p.x, p.y);
  return out;
}

const char* anchor_text(sim::TextAlign align) {
  switch (align) {
    case sim::TextAlign::kLeft: return "start";
    case sim::TextAlign::kCentre: return "middle";
    case sim::TextAlign::kRight: return "end";
  }
  return "start";
}

}  // namespace

RasterCanvas::RasterCanvas(cv::Size size) : image_(size, CV_8UC3, sim::to_bgr(kWhite)) {}

void RasterCanvas::line(cv::Point2d from, cv::Point2d to, sim::Rgb colour, double width, bool dashed) {
  if (!dashed) {
    sim::draw_line(image_, from, to, colour, width);
    return;
  }
  const cv::Point2d d = to - from;
  const double length = std::hypot(d.x, d.y);
  for (double at = 0.0; at < length; at += kDash + kDashGap) {
    sim::draw_line(image_, from + d * (at / length), from + d * (std::min(at + kDash, length) / length), colour, width);
  }
}

void RasterCanvas::fill_polygon(const std::vector<cv::Point2d>& corners, sim::Rgb colour) {
  sim::fill_convex(image_, corners, colour);
}

void RasterCanvas::outline_polygon(const std::vector<cv::Point2d>& corners, sim::Rgb colour, double width) {
  sim::draw_polyline(image_, corners, colour, width, true);
}

void RasterCanvas::circle(cv::Point2d centre, double radius, sim::Rgb colour, double width) {
  sim::draw_circle(image_, centre, radius, colour, width);
}

void RasterCanvas::text(const std::string& text, cv::Point2d anchor, double height, sim::Rgb colour, sim::TextAlign align,
                        bool bold) {
  sim::draw_text(image_, text, anchor, height, colour, align, bold);
}

void RasterCanvas::vertical_text(const std::string& text, cv::Point2d centre, double height, sim::Rgb colour) {
  // Drawn level on a white strip, turned, and laid on with the darker of each two pixels.
  const int w = static_cast<int>(std::ceil(sim::text_width(text, height))) + 8;
  const int h = static_cast<int>(std::ceil(2.0 * height)) + 8;
  cv::Mat strip(h, w, image_.type(), sim::to_bgr(kWhite));
  sim::draw_text(strip, text, {w / 2.0, 4.0 + 1.4 * height}, height, colour, sim::TextAlign::kCentre);
  cv::Mat turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const cv::Point origin(static_cast<int>(centre.x) - turned.cols / 2, static_cast<int>(centre.y) - turned.rows / 2);
  const cv::Rect visible = cv::Rect(origin, turned.size()) & cv::Rect(0, 0, image_.cols, image_.rows);
  cv::Mat target = image_(visible);
  cv::min(target, turned(visible - origin), target);
}

SvgCanvas::SvgCanvas(cv::Size size) : size_(size) {}

void SvgCanvas::line(cv::Point2d from, cv::Point2d to, sim::Rgb colour, double width, bool dashed) {
  body_ << fmt::format("<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" stroke-width=\"{:g}\"{}/>\n",
                       from.x, from.y, to.x, to.y, colour_text(colour), width,
                       dashed ? fmt::format(" stroke-dasharray=\"{:g} {:g}\"", kDash, kDashGap) : "");
}

void SvgCanvas::fill_polygon(const std::vector<cv::Point2d>& corners, sim::Rgb colour) {
  body_ << fmt::format("<polygon points=\"{}\" fill=\"{}\"/>\n", points_text(corners), colour_text(colour));
}

void SvgCanvas::outline_polygon(const std::vector<cv::Point2d>& corners, sim::Rgb colour, double width) {
  body_ << fmt::format("<polygon points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{:g}\"/>\n", points_text(corners),
                       colour_text(colour), width);
}

void SvgCanvas::circle(cv::Point2d centre, double radius, sim::Rgb colour, double width) {
  body_ << fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:g}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{:g}\"/>\n",
                       centre.x, centre.y, radius, colour_text(colour), width);
}

void SvgCanvas::text(const std::string& text, cv::Point2d anchor, double height, sim::Rgb colour, sim::TextAlign align,
                     bool bold) {
  body_ << fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"{:.1f}\" text-anchor=\"{}\" fill=\"{}\"{}>{}</text>\n",
                       anchor.x, anchor.y, font_size(height), anchor_text(align), colour_text(colour),
                       bold ? " font-weight=\"bold\"" : "", xml_escaped(text));
}

void SvgCanvas::vertical_text(const std::string& text, cv::Point2d centre, double height, sim::Rgb colour) {
  // The baseline a third of a capital below the centre, so the letters sit across it.
  body_ << fmt::format("<text transform=\"translate({:.1f},{:.1f}) rotate(-90)\" font-size=\"{:.1f}\" "
                       "text-anchor=\"middle\" fill=\"{}\">{}</text>\n",
                       centre.x + height / 2.0, centre.y, font_size(height), colour_text(colour), xml_escaped(text));
}

std::string SvgCanvas::document() const {
  return fmt::format("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
                     "font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n{2}</svg>\n",
                     size_.width, size_.height, body_.str());
}

}  // namespace mmc::tools
