#include "tools/analysis/report/svg_timeline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "tools/analysis/report/svg_text.hpp"

namespace mmc::tools {
namespace {

constexpr double kWidth = 1200.0;
constexpr double kMarginLeft = 90.0;    // room for the y labels
constexpr double kMarginRight = 190.0;  // room for the legend
constexpr double kMarginTop = 60.0;     // the title and the marker labels
constexpr double kPanelHeight = 170.0;
constexpr double kPanelGap = 50.0;
constexpr double kMarginBottom = 50.0;

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return !(lo <= hi); }
  // A little room above and below; a flat line gets a unit band.
  Range padded() const {
    if (empty()) return {0.0, 1.0};
    const double span = hi - lo;
    if (span <= 1e-12 * std::max(1.0, std::abs(hi))) return {lo - 0.5, hi + 0.5};
    return {lo - 0.05 * span, hi + 0.05 * span};
  }
};

// About five round tick values across [lo, hi].
std::vector<double> ticks(const Range& r) {
  const double raw = (r.hi - r.lo) / 5.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  std::vector<double> out;
  for (double v = std::ceil(r.lo / step) * step; v <= r.hi + 1e-9 * step; v += step) out.push_back(v);
  return out;
}

std::string number(double v) { return fmt::format("{:.6g}", std::abs(v) < 1e-12 ? 0.0 : v); }

}  // namespace

std::string timeline_svg(const Timeline& timeline) {
  Range t_range;
  for (const TimelinePanel& p : timeline.panels) {
    for (const TimelineSeries& s : p.series) {
      for (const double t : s.t) t_range.add(t);
    }
  }
  for (const TimelineMarker& m : timeline.markers) t_range.add(m.t);
  if (t_range.empty()) t_range = {0.0, 1.0};
  if (t_range.hi <= t_range.lo) t_range.hi = t_range.lo + 1.0;
  const double plot_w = kWidth - kMarginLeft - kMarginRight;
  const auto px = [&](double t) { return kMarginLeft + (t - t_range.lo) / (t_range.hi - t_range.lo) * plot_w; };
  const double height = kMarginTop + static_cast<double>(timeline.panels.size()) * (kPanelHeight + kPanelGap) + kMarginBottom;

  std::ostringstream svg;
  svg << fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      kWidth, height);
  svg << fmt::format("<text x=\"{}\" y=\"24\" font-size=\"16\" font-weight=\"bold\">{}</text>\n", kMarginLeft,
                     xml_escaped(timeline.title));
  const double bottom_of_panels = kMarginTop + static_cast<double>(timeline.panels.size()) * (kPanelHeight + kPanelGap);
  for (const TimelineMarker& m : timeline.markers) {
    svg << fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"{3}\" stroke-width=\"1\" opacity=\"0.6\">"
        "<title>{4}</title></line>\n",
        px(m.t), kMarginTop - 8, bottom_of_panels - kPanelGap, m.colour, xml_escaped(m.label));
  }
  for (std::size_t k = 0; k < timeline.panels.size(); ++k) {
    const TimelinePanel& panel = timeline.panels[k];
    const double top = kMarginTop + static_cast<double>(k) * (kPanelHeight + kPanelGap) + 16.0;
    const double bottom = top + kPanelHeight - 16.0;
    svg << fmt::format("<text x=\"{}\" y=\"{}\" font-weight=\"bold\">{}</text>\n", kMarginLeft, top - 6,
                       xml_escaped(panel.title));
    svg << fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#888\"/>\n", kMarginLeft,
                       top, plot_w, bottom - top);
    svg << fmt::format(
        "<text transform=\"translate({},{}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n", 18,
        (top + bottom) / 2, xml_escaped(panel.y_label));
    Range y_range;
    bool any = false;
    for (const TimelineSeries& s : panel.series) {
      for (const double y : s.y) y_range.add(y);
      any = any || !s.t.empty();
    }
    for (const TimelineLevel& l : panel.levels) y_range.add(l.y);
    if (!any) {
      svg << fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\" fill=\"#888\">no data in this log</text>\n",
                         kMarginLeft + plot_w / 2, (top + bottom) / 2);
      continue;
    }
    const Range r = y_range.padded();
    const auto py = [&](double y) { return bottom - (y - r.lo) / (r.hi - r.lo) * (bottom - top); };
    for (const double v : ticks(r)) {
      svg << fmt::format(
          "<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#eee\"/>"
          "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>\n",
          kMarginLeft, py(v), kMarginLeft + plot_w, kMarginLeft - 6, py(v) + 4, number(v));
    }
    for (const TimelineLevel& l : panel.levels) {
      svg << fmt::format(
          "<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#c00\" stroke-dasharray=\"6 4\"/>"
          "<text x=\"{3}\" y=\"{4:.1f}\" fill=\"#c00\" font-size=\"10\">{5}</text>\n",
          kMarginLeft, py(l.y), kMarginLeft + plot_w, kMarginLeft + 4, py(l.y) - 3, xml_escaped(l.label));
    }
    double legend_y = top + 12;
    for (const TimelineSeries& s : panel.series) {
      std::string path;
      bool pen_down = false;
      for (std::size_t i = 0; i < s.t.size() && i < s.y.size(); ++i) {
        if (!std::isfinite(s.y[i])) {
          pen_down = false;
          continue;
        }
        path += fmt::format("{}{:.1f},{:.1f} ", pen_down ? "L" : "M", px(s.t[i]), py(s.y[i]));
        pen_down = true;
      }
      svg << fmt::format("<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.3\"{}/>\n", path, s.colour,
                         s.dashed ? " stroke-dasharray=\"5 3\"" : "");
      svg << fmt::format(
          "<line x1=\"{0}\" y1=\"{1}\" x2=\"{2}\" y2=\"{1}\" stroke=\"{3}\" stroke-width=\"2\"{4}/>"
          "<text x=\"{5}\" y=\"{6}\">{7}</text>\n",
          kMarginLeft + plot_w + 12, legend_y, kMarginLeft + plot_w + 36, s.colour, s.dashed ? " stroke-dasharray=\"5 3\"" : "",
          kMarginLeft + plot_w + 42, legend_y + 4, xml_escaped(s.label));
      legend_y += 16;
    }
    for (const double v : ticks(t_range)) {
      svg << fmt::format("<text x=\"{:.1f}\" y=\"{}\" text-anchor=\"middle\" fill=\"#555\">{}</text>\n", px(v),
                         bottom + 14, number(v));
    }
  }
  svg << fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", kMarginLeft + plot_w / 2,
                     height - 14, xml_escaped(timeline.t_label));
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace mmc::tools
