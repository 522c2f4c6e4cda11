#pragma once
// Timelines as SVG: panels stacked over one shared time axis, each with its own y axis, lines
// and a legend, and vertical markers across every panel (plans, separations). Written as text,
// so a figure opens in any browser and stays sharp in a paper.

#include <optional>
#include <string>
#include <vector>

namespace mmc::tools {

struct TimelineSeries {
  std::string label;
  std::string colour;  // any SVG colour: "#1f77b4"
  bool dashed = false;
  std::vector<double> t;  // s, increasing
  std::vector<double> y;  // NaN breaks the line
};

/// A horizontal line across a panel, such as a current limit.
struct TimelineLevel {
  double y = 0.0;
  std::string label;
};

struct TimelinePanel {
  std::string title;
  std::string y_label;  // with its unit: "current (A)"
  std::vector<TimelineSeries> series;
  std::vector<TimelineLevel> levels;
};

struct TimelineMarker {
  double t = 0.0;
  std::string label;   // shown when hovered (an SVG title) and, short, at the top
  std::string colour;
};

struct Timeline {
  std::string title;
  std::string t_label = "time (s)";
  std::vector<TimelinePanel> panels;
  std::vector<TimelineMarker> markers;
};

/// The figure as an SVG document, 1200 px wide, ~220 px per panel. Panels without data say so
/// instead of drawing an empty axis.
std::string timeline_svg(const Timeline& timeline);

}  // namespace mmc::tools
