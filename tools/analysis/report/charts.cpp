#include "tools/analysis/report/charts.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "tools/analysis/report/chart_canvas.hpp"
#include "tools/analysis/report/experiment_statistics.hpp"

namespace mmc::tools {
namespace {

using sim::Rgb;
using sim::TextAlign;

// Capital-letter heights of the text, px.
constexpr double kTitleText = 15.0;
constexpr double kText = 11.0;
// Margins around the plot area, px: room for the title and legend above, the tick labels and
// the turned y label on the left; below, the counts, two lines of category labels and the x
// axis title, at these depths under the axis.
constexpr int kLeft = 86;
constexpr int kRight = 24;
constexpr int kTop = 74;
constexpr int kBottom = 96;
constexpr double kCountsDepth = 15.0;
constexpr double kCategoryDepth = 36.0;
constexpr double kXLabelDepth = 84.0;
// Each series takes a slot of this width within a category; boxes and bars are narrower.
constexpr double kSlot = 26.0;
constexpr double kGlyph = 18.0;
constexpr double kCategoryPadding = 22.0;

constexpr Rgb kInk{40, 40, 40};
constexpr Rgb kGrid{222, 222, 222};
constexpr Rgb kSeparator{238, 238, 238};

Rgb blend_with_white(Rgb c, double keep) {
  const auto mix = [&](std::uint8_t v) { return static_cast<std::uint8_t>(std::lround(keep * v + (1.0 - keep) * 255.0)); };
  return {mix(c.r), mix(c.g), mix(c.b)};
}

std::string number_text(double v) {
  return fmt::format("{:g}", v);
}

std::vector<std::string> split_at_dashes(const std::string& label) {
  std::vector<std::string> pieces;
  std::size_t begin = 0;
  for (std::size_t dash = label.find('-'); dash != std::string::npos; dash = label.find('-', begin)) {
    pieces.push_back(label.substr(begin, dash - begin));
    begin = dash + 1;
  }
  pieces.push_back(label.substr(begin));
  return pieces;
}

// The label in one line if it fits `width`, else broken at its dashes.
std::vector<std::string> label_lines(const std::string& label, double width) {
  if (sim::text_width(label, kText) <= width) return {label};
  return split_at_dashes(label);
}

double category_width(const ChartSpec& spec) {
  double width = static_cast<double>(spec.series.size()) * kSlot + kCategoryPadding;
  for (const std::string& label : spec.categories) {
    for (const std::string& piece : split_at_dashes(label)) width = std::max(width, sim::text_width(piece, kText) + 12.0);
  }
  return width;
}

// The y axis: its range, its ticks and where a value lands (0 at the bottom, 1 at the top).
struct Axis {
  double lo = 0.0;
  double hi = 1.0;
  bool log = false;
  std::vector<double> ticks;

  double unit(double v) const {
    const double u = log ? (std::log10(std::max(v, lo)) - std::log10(lo)) / (std::log10(hi) - std::log10(lo))
                         : (v - lo) / (hi - lo);
    return std::clamp(u, 0.0, 1.0);
  }
};

double nice_step(double span) {
  const double raw = span / 6.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / magnitude;
  return (norm <= 1.0 ? 1.0 : norm <= 2.0 ? 2.0 : norm <= 5.0 ? 5.0 : 10.0) * magnitude;
}

Axis make_axis(const ChartSpec& spec) {
  std::vector<double> data;
  for (const ChartSeries& s : spec.series) {
    for (const std::vector<double>& values : s.values) data.insert(data.end(), values.begin(), values.end());
  }
  if (spec.reference) data.push_back(spec.reference->value);
  Axis axis;
  axis.log = spec.log_y;
  if (axis.log) {
    std::vector<double> positive;
    std::copy_if(data.begin(), data.end(), std::back_inserter(positive), [](double v) { return v > 0.0; });
    const auto [min, max] = positive.empty() ? std::pair(1.0, 10.0)
                                             : std::pair(*std::min_element(positive.begin(), positive.end()),
                                                         *std::max_element(positive.begin(), positive.end()));
    axis.lo = spec.y_min.value_or(std::pow(10.0, std::floor(std::log10(min))));
    axis.hi = spec.y_max.value_or(std::pow(10.0, std::ceil(std::log10(max))));
    if (axis.hi <= axis.lo) axis.hi = axis.lo * 10.0;
    const bool few_decades = std::log10(axis.hi / axis.lo) <= 2.01;
    for (double decade = axis.lo; decade <= axis.hi * 1.0001; decade *= 10.0) {
      for (const double m : {1.0, 2.0, 5.0}) {
        if ((m == 1.0 || few_decades) && decade * m <= axis.hi * 1.0001) axis.ticks.push_back(decade * m);
      }
    }
    return axis;
  }
  const double min = data.empty() ? 0.0 : std::min(0.0, *std::min_element(data.begin(), data.end()));
  const double max = data.empty() ? 1.0 : *std::max_element(data.begin(), data.end());
  axis.lo = spec.y_min.value_or(min);
  axis.hi = spec.y_max.value_or(max);
  if (axis.hi <= axis.lo) axis.hi = axis.lo + 1.0;
  const double step = nice_step(axis.hi - axis.lo);
  if (!spec.y_min) axis.lo = std::floor(axis.lo / step) * step;
  if (!spec.y_max) axis.hi = std::ceil(axis.hi / step) * step;
  for (double t = axis.lo; t <= axis.hi + 1e-9 * step; t += step) axis.ticks.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return axis;
}

void fill_rect(ChartCanvas& canvas, double left, double top, double right, double bottom, Rgb colour) {
  canvas.fill_polygon({{left, top}, {right, top}, {right, bottom}, {left, bottom}}, colour);
}

void outline_rect(ChartCanvas& canvas, double left, double top, double right, double bottom, Rgb colour) {
  canvas.outline_polygon({{left, top}, {right, top}, {right, bottom}, {left, bottom}}, colour, 1.5);
}

// Where things go on the canvas.
struct Frame {
  cv::Size size;
  double plot_left = 0, plot_right = 0, plot_top = 0, plot_bottom = 0;
  double category_width = 0;
  Axis axis;

  double y(double v) const { return plot_bottom - axis.unit(v) * (plot_bottom - plot_top); }
  // Centre of series s's slot in category c.
  double x(std::size_t c, std::size_t s, std::size_t series) const {
    const double first = plot_left + static_cast<double>(c) * category_width +
                         (category_width - static_cast<double>(series) * kSlot) / 2.0;
    return first + (static_cast<double>(s) + 0.5) * kSlot;
  }
};

void draw_legend(ChartCanvas& canvas, const ChartSpec& spec, double width) {
  const auto entry_width = [](const ChartSeries& s) { return 16.0 + sim::text_width(s.name, kText) + 22.0; };
  double total = 0.0;
  for (const ChartSeries& s : spec.series) total += entry_width(s);
  double x = (width - total) / 2.0;
  const double y = 52.0;
  for (const ChartSeries& s : spec.series) {
    fill_rect(canvas, x, y - kText, x + 11.0, y, s.colour);
    canvas.text(s.name, {x + 16.0, y}, kText, kInk);
    x += entry_width(s);
  }
}

// Each box's or bar's sample count in its series' colour, in a row under the axis headed "n".
void draw_counts(ChartCanvas& canvas, const ChartSpec& spec, const Frame& f) {
  bool any = false;
  for (std::size_t s = 0; s < spec.series.size(); ++s) {
    const ChartSeries& series = spec.series[s];
    for (std::size_t c = 0; c < spec.categories.size() && c < series.counts.size(); ++c) {
      canvas.text(std::to_string(series.counts[c]), {f.x(c, s, spec.series.size()), f.plot_bottom + kCountsDepth},
                     0.8 * kText, series.colour, TextAlign::kCentre);
      any = true;
    }
  }
  if (any) canvas.text("n", {f.plot_left - 9.0, f.plot_bottom + kCountsDepth}, 0.8 * kText, kInk, TextAlign::kRight);
}

// Canvas, title, legend, grid, ticks, separators, reference line and category labels; the
// caller draws the data, then the axes go on top.
void draw_chart(ChartCanvas& canvas, const ChartSpec& spec, const std::function<void(ChartCanvas&, const Frame&)>& draw_data) {
  Frame f;
  f.size = chart_size(spec);
  f.plot_left = kLeft;
  f.plot_right = f.size.width - kRight;
  f.plot_top = kTop;
  f.plot_bottom = f.size.height - kBottom;
  f.category_width = (f.plot_right - f.plot_left) / static_cast<double>(std::max<std::size_t>(spec.categories.size(), 1));
  f.axis = make_axis(spec);

  canvas.text(spec.title, {f.size.width / 2.0, 26.0}, kTitleText, kInk, TextAlign::kCentre, true);
  draw_legend(canvas, spec, f.size.width);
  for (const double t : f.axis.ticks) {
    canvas.line({f.plot_left, f.y(t)}, {f.plot_right, f.y(t)}, kGrid, 1.0);
    canvas.line({f.plot_left - 5.0, f.y(t)}, {f.plot_left, f.y(t)}, kInk, 1.5);
    canvas.text(number_text(t), {f.plot_left - 9.0, f.y(t) + kText / 2.0}, kText, kInk, TextAlign::kRight);
  }
  for (std::size_t c = 1; c < spec.categories.size(); ++c) {
    const double x = f.plot_left + static_cast<double>(c) * f.category_width;
    canvas.line({x, f.plot_top}, {x, f.plot_bottom}, kSeparator, 1.0);
  }
  if (spec.reference) {
    const double y = f.y(spec.reference->value);
    canvas.line({f.plot_left, y}, {f.plot_right, y}, kInk, 1.5, true);
    canvas.text(spec.reference->label, {f.plot_right - 4.0, y - 5.0}, kText, kInk, TextAlign::kRight);
  }
  draw_data(canvas, f);
  canvas.line({f.plot_left, f.plot_top}, {f.plot_left, f.plot_bottom}, kInk, 1.5);
  canvas.line({f.plot_left, f.plot_bottom}, {f.plot_right, f.plot_bottom}, kInk, 1.5);
  draw_counts(canvas, spec, f);
  for (std::size_t c = 0; c < spec.categories.size(); ++c) {
    const double centre = f.plot_left + (static_cast<double>(c) + 0.5) * f.category_width;
    const std::vector<std::string> lines = label_lines(spec.categories[c], f.category_width - 6.0);
    for (std::size_t k = 0; k < lines.size(); ++k) {
      canvas.text(lines[k], {centre, f.plot_bottom + kCategoryDepth + 16.0 * static_cast<double>(k)}, kText,
                     kInk, TextAlign::kCentre);
    }
  }
  if (!spec.x_label.empty()) {
    canvas.text(spec.x_label, {(f.plot_left + f.plot_right) / 2.0, f.plot_bottom + kXLabelDepth}, kText, kInk,
                   TextAlign::kCentre);
  }
  canvas.vertical_text(spec.y_label, {18.0, (f.plot_top + f.plot_bottom) / 2.0}, kText, kInk);
}

void draw_box(ChartCanvas& canvas, const Frame& f, double x, const std::vector<double>& values, Rgb colour) {
  const double q1 = quantile(values, 0.25);
  const double median = quantile(values, 0.5);
  const double q3 = quantile(values, 0.75);
  const double reach = 1.5 * (q3 - q1);
  double low = q1;
  double high = q3;
  for (const double v : values) {
    if (v >= q1 - reach) low = std::min(low, v);
    if (v <= q3 + reach) high = std::max(high, v);
  }
  const double half = kGlyph / 2.0;
  canvas.line({x, f.y(q1)}, {x, f.y(low)}, colour, 1.5);
  canvas.line({x, f.y(q3)}, {x, f.y(high)}, colour, 1.5);
  canvas.line({x - half / 2.0, f.y(low)}, {x + half / 2.0, f.y(low)}, colour, 1.5);
  canvas.line({x - half / 2.0, f.y(high)}, {x + half / 2.0, f.y(high)}, colour, 1.5);
  fill_rect(canvas, x - half, f.y(q3), x + half, f.y(q1), blend_with_white(colour, 0.45));
  outline_rect(canvas, x - half, f.y(q3), x + half, f.y(q1), colour);
  canvas.line({x - half, f.y(median)}, {x + half, f.y(median)}, kInk, 2.0);
  for (const double v : values) {
    if (v < low || v > high) canvas.circle({x, f.y(v)}, 2.5, colour, 1.2);
  }
}

void box_plot(ChartCanvas& target, const ChartSpec& spec) {
  draw_chart(target, spec, [&](ChartCanvas& canvas, const Frame& f) {
    for (std::size_t s = 0; s < spec.series.size(); ++s) {
      for (std::size_t c = 0; c < spec.categories.size() && c < spec.series[s].values.size(); ++c) {
        if (spec.series[s].values[c].empty()) continue;
        draw_box(canvas, f, f.x(c, s, spec.series.size()), spec.series[s].values[c], spec.series[s].colour);
      }
    }
  });
}

void bar_chart(ChartCanvas& target, const ChartSpec& spec) {
  draw_chart(target, spec, [&](ChartCanvas& canvas, const Frame& f) {
    for (std::size_t s = 0; s < spec.series.size(); ++s) {
      for (std::size_t c = 0; c < spec.categories.size() && c < spec.series[s].values.size(); ++c) {
        if (spec.series[s].values[c].empty()) continue;
        const double x = f.x(c, s, spec.series.size());
        // A zero still shows, as a thin bar, so that it reads apart from "no data".
        const double top = std::min(f.y(spec.series[s].values[c].front()), f.plot_bottom - 2.0);
        fill_rect(canvas, x - kGlyph / 2.0, top, x + kGlyph / 2.0, f.plot_bottom, spec.series[s].colour);
        if (c < spec.series[s].intervals.size() && spec.series[s].intervals[c]) {
          const auto [low, high] = *spec.series[s].intervals[c];
          const double cap = kGlyph / 4.0;
          canvas.line({x, f.y(low)}, {x, f.y(high)}, kInk, 1.5);
          canvas.line({x - cap, f.y(low)}, {x + cap, f.y(low)}, kInk, 1.5);
          canvas.line({x - cap, f.y(high)}, {x + cap, f.y(high)}, kInk, 1.5);
        }
      }
    }
  });
}

using Drawing = void (*)(ChartCanvas&, const ChartSpec&);

cv::Mat raster(const ChartSpec& spec, Drawing draw) {
  RasterCanvas canvas(chart_size(spec));
  draw(canvas, spec);
  return canvas.image();
}

std::string svg(const ChartSpec& spec, Drawing draw) {
  SvgCanvas canvas(chart_size(spec));
  draw(canvas, spec);
  return canvas.document();
}

}  // namespace

cv::Size chart_size(const ChartSpec& spec) {
  const double plot = category_width(spec) * static_cast<double>(std::max<std::size_t>(spec.categories.size(), 1));
  return {std::max(kChartMinWidth, kLeft + kRight + static_cast<int>(std::ceil(plot))), kChartHeight};
}

cv::Mat draw_box_plot(const ChartSpec& spec) { return raster(spec, box_plot); }
cv::Mat draw_bar_chart(const ChartSpec& spec) { return raster(spec, bar_chart); }
std::string box_plot_svg(const ChartSpec& spec) { return svg(spec, box_plot); }
std::string bar_chart_svg(const ChartSpec& spec) { return svg(spec, bar_chart); }

}  // namespace mmc::tools
