#pragma once
// Where the report's charts are drawn: the same drawing calls make a PNG (antialiased, on an
// OpenCV image) or an SVG document (vector, sharp in a paper), so one layout serves both.
//
// Coordinates are pixels from the top-left corner; text sizes are capital-letter heights, and
// widths come from sim::text_width on both canvases, so an SVG lays out as its PNG does (the
// browser's sans-serif runs a little narrower than the Hershey font).

#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/render/antialiased_draw.hpp"

namespace mmc::tools {

class ChartCanvas {
 public:
  virtual ~ChartCanvas() = default;
  virtual void line(cv::Point2d from, cv::Point2d to, sim::Rgb colour, double width, bool dashed = false) = 0;
  virtual void fill_polygon(const std::vector<cv::Point2d>& corners, sim::Rgb colour) = 0;  // convex
  virtual void outline_polygon(const std::vector<cv::Point2d>& corners, sim::Rgb colour, double width) = 0;
  virtual void circle(cv::Point2d centre, double radius, sim::Rgb colour, double width) = 0;
  /// Text on the baseline through `anchor`, aligned there as `align` says.
  virtual void text(const std::string& text, cv::Point2d anchor, double height, sim::Rgb colour,
                    sim::TextAlign align = sim::TextAlign::kLeft, bool bold = false) = 0;
  /// Text turned a quarter turn counter-clockwise, centred on `centre`.
  virtual void vertical_text(const std::string& text, cv::Point2d centre, double height, sim::Rgb colour) = 0;
};

/// A white 8-bit BGR image.
class RasterCanvas final : public ChartCanvas {
 public:
  explicit RasterCanvas(cv::Size size);
  void line(cv::Point2d from, cv::Point2d to, sim::Rgb colour, double width, bool dashed) override;
  void fill_polygon(const std::vector<cv::Point2d>& corners, sim::Rgb colour) override;
  void outline_polygon(const std::vector<cv::Point2d>& corners, sim::Rgb colour, double width) override;
  void circle(cv::Point2d centre, double radius, sim::Rgb colour, double width) override;
  void text(const std::string& text, cv::Point2d anchor, double height, sim::Rgb colour, sim::TextAlign align,
            bool bold) override;
  void vertical_text(const std::string& text, cv::Point2d centre, double height, sim::Rgb colour) override;
  const cv::Mat& image() const { return image_; }

 private:
  cv::Mat image_;
};

/// An SVG document on a white background.
class SvgCanvas final : public ChartCanvas {
 public:
  explicit SvgCanvas(cv::Size size);
  void line(cv::Point2d from, cv::Point2d to, sim::Rgb colour, double width, bool dashed) override;
  void fill_polygon(const std::vector<cv::Point2d>& corners, sim::Rgb colour) override;
  void outline_polygon(const std::vector<cv::Point2d>& corners, sim::Rgb colour, double width) override;
  void circle(cv::Point2d centre, double radius, sim::Rgb colour, double width) override;
  void text(const std::string& text, cv::Point2d anchor, double height, sim::Rgb colour, sim::TextAlign align,
            bool bold) override;
  void vertical_text(const std::string& text, cv::Point2d centre, double height, sim::Rgb colour) override;
  /// The whole document, closed.
  std::string document() const;

 private:
  std::ostringstream body_;
  cv::Size size_;
};

}  // namespace mmc::tools
