#pragma once
// The charts of `mmc report`, as PNG images and as SVG documents from one layout
// (tools/analysis/report/chart_canvas.hpp): box plots (planning time, cost) and grouped bars
// (success rate) over the parameter points of a suite, one box or bar per strategy.
//
// Layout: title on top, the legend below it, the y axis on the left with its label turned up,
// a light grid at the ticks, under the x axis a row "n" with each box's or bar's sample count,
// then the categories (labels broken at '-' when they are too wide for their slot) and the x
// axis title; faint lines between categories. Charts are kChartHeight px
// high and at least kChartMinWidth px wide, wider when the categories need the room
// (chart_size says how wide, before drawing).

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/render/antialiased_draw.hpp"

namespace mmc::tools {

inline constexpr int kChartHeight = 480;
inline constexpr int kChartMinWidth = 640;

struct ChartSeries {
  std::string name;
  sim::Rgb colour;
  /// Per category: the samples of a box, or the one value of a bar; empty where there is none.
  std::vector<std::vector<double>> values;
  /// Per category, the number of samples behind it, shown under the axis (none when empty).
  std::vector<std::size_t> counts = {};
  /// Per category, an interval drawn as an error bar over a bar (a rate's confidence interval).
  std::vector<std::optional<std::pair<double, double>>> intervals = {};
};

/// A dashed horizontal line across the plot, such as the time limit.
struct ReferenceLine {
  double value = 0.0;
  std::string label;
};

struct ChartSpec {
  std::string title;
  std::string y_label;
  std::string x_label;                  // what the categories are, with its unit
  std::vector<std::string> categories;  // left to right
  std::vector<ChartSeries> series;      // side by side within each category, in legend order
  /// A logarithmic y axis (decades), for quantities that span orders of magnitude; values at or
  /// below zero are drawn at the bottom of the axis.
  bool log_y = false;
  std::optional<double> y_min;  // fixed ends of the y axis; from the data otherwise
  std::optional<double> y_max;
  std::optional<ReferenceLine> reference;
};

cv::Size chart_size(const ChartSpec& spec);

/// Tukey box plots: the box from the first to the third quartile with a line at the median,
/// whiskers to the furthest samples within 1.5 interquartile ranges of the box, and the
/// samples beyond as small rings. Quartiles as tools/analysis/report/experiment_statistics.hpp's quantile.
cv::Mat draw_box_plot(const ChartSpec& spec);

/// One bar per series and category, from the bottom of the axis up to the value, with its
/// interval as an error bar when the series has one.
cv::Mat draw_bar_chart(const ChartSpec& spec);

/// The same charts as SVG documents.
std::string box_plot_svg(const ChartSpec& spec);
std::string bar_chart_svg(const ChartSpec& spec);

}  // namespace mmc::tools
