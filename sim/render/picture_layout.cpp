#include "sim/render/picture_layout.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/image_size.hpp"

namespace mmc::sim {
namespace {

// Sizes at a 1000-px-wide picture (scaled with the width), px.
constexpr double kPanelWidth = 280.0;
constexpr double kMarginLeft = 56.0;    // room for the y-axis labels
constexpr double kMarginBottom = 36.0;  // room for the x-axis labels
constexpr double kMarginTop = 20.0;
constexpr double kMarginRight = 24.0;   // between the east wall and the panel
constexpr double kWall = 10.0;
constexpr double kRow = 22.0;
constexpr double kPanelPadding = 14.0;
constexpr double kMaxHeightPerWidth = 1.5;
constexpr double kMinUiScale = 0.75;

// The side panel's sections, in rows, top to bottom.
constexpr double kTextRows = 5.0;       // title, cube count, time, motion, cost
constexpr double kCompassRows = 6.5;    // the dial with N/E/S/W labels, and the azimuth line
constexpr double kElevationRows = 3.6;  // the side view, and its caption
constexpr double kLegendRows = 7.0;     // one per legend entry
constexpr double kScaleRows = 3.5;      // the bar with its label, and the workspace size
constexpr double kGapRows = 0.6;        // between sections
constexpr double kPanelRows =
    kTextRows + kCompassRows + kElevationRows + kLegendRows + kScaleRows + 5.0 * kGapRows;

}  // namespace

double nice_length_at_least(double at_least) {
  if (!(at_least > 0.0) || !std::isfinite(at_least)) {
    throw std::invalid_argument("nice_length_at_least: needs a positive finite length");
  }
  const double decade = std::pow(10.0, std::floor(std::log10(at_least)));
  for (const double mantissa : {1.0, 2.0, 5.0, 10.0}) {
    // A relative slack so that an exact 2·10^k is not rounded up to 5·10^k.
    if (mantissa * decade >= at_least * (1.0 - 1e-9)) return mantissa * decade;
  }
  return 10.0 * decade;
}

PictureLayout layout_picture(const Workspace& workspace, int width) {
  if (width < kMinPictureWidth || width > kMaxPictureWidth) {
    throw std::invalid_argument("layout_picture: width " + std::to_string(width) +
                                " px is outside [" + std::to_string(kMinPictureWidth) + ", " +
                                std::to_string(kMaxPictureWidth) + "]");
  }
  if (!(workspace.width > 0.0) || !(workspace.height > 0.0)) {
    throw std::invalid_argument("layout_picture: the workspace must have a positive size");
  }
  PictureLayout l;
  // Below 750 px the panel keeps its size, so its text stays legible.
  const double s = std::max(kMinUiScale, width / 1000.0);
  l.ui_scale = s;
  l.row = kRow * s;
  l.wall = std::max(2.0, std::round(kWall * s));

  const double panel_width = std::round(kPanelWidth * s);
  const double left = std::round(kMarginLeft * s) + l.wall;
  const double top = std::round(kMarginTop * s) + l.wall;
  const double room_x = width - panel_width - left - std::round(kMarginRight * s) - l.wall;
  // A tall workspace is drawn at most kMaxHeightPerWidth × width high, and the whole picture
  // stays within mmc's image limit.
  const double bottom = l.wall + std::round(kMarginBottom * s);
  const double room_y = std::min(kMaxHeightPerWidth * width, kMaxImageSide - top - bottom);
  const double pixels_per_metre = std::min(room_x / workspace.width, room_y / workspace.height);
  const double ws_width = pixels_per_metre * workspace.width;
  const double ws_height = pixels_per_metre * workspace.height;

  const double content_height = top + ws_height + bottom;
  const double panel_height = kPanelRows * l.row + 2.0 * kPanelPadding * s;
  // Even, because MPEG-4 video needs even frame sizes.
  int height = static_cast<int>(std::ceil(std::max(content_height, panel_height)));
  height += height % 2;
  l.size = {width, height};

  // Centre the workspace vertically when the panel is the taller part.
  const double ws_top = top + std::floor((height - content_height) / 2.0);
  l.workspace = {left, ws_top, ws_width, ws_height};
  l.world = {pixels_per_metre, {left, ws_top + ws_height}};

  const int panel_x = width - static_cast<int>(panel_width);
  l.panel = {panel_x, 0, static_cast<int>(panel_width), height};
  const int pad = static_cast<int>(std::round(kPanelPadding * s));
  const int inner_x = panel_x + pad;
  const int inner_w = static_cast<int>(panel_width) - 2 * pad;
  double y = std::max(static_cast<double>(pad), (height - panel_height) / 2.0 + pad);
  const auto section = [&](double rows) {
    const cv::Rect r(inner_x, static_cast<int>(std::round(y)), inner_w,
                     static_cast<int>(std::round(rows * l.row)));
    y += (rows + kGapRows) * l.row;
    return r;
  };
  l.text = section(kTextRows);
  const cv::Rect compass = section(kCompassRows);
  l.compass_radius = 1.9 * l.row;
  l.compass_centre = {compass.x + compass.width / 2.0, compass.y + 2.7 * l.row};
  l.elevation = section(kElevationRows);
  l.legend = section(kLegendRows);
  l.scale = section(kScaleRows);
  return l;
}

}  // namespace mmc::sim
