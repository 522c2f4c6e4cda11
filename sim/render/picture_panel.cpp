#include "sim/render/picture_panel.hpp"

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "sim/render/cube_drawing.hpp"

namespace mmc::sim {
namespace {

constexpr double kIconTilt = radians(18.0);  // how far the elevation icon tips its cube


// Text shortened with "..." until it fits `width` px.
std::string fitted(std::string text, double width, double height, bool bold) {
  if (text_width(text, height, bold) <= width) return text;
  while (!text.empty() && text_width(text + "...", height, bold) > width) text.pop_back();
  return text + "...";
}

cv::Point2d left_baseline(const cv::Rect& section, double row, double rows_down) {
  return {static_cast<double>(section.x), section.y + (rows_down + 0.75) * row};
}

void draw_text_block(cv::Mat& image, const PictureLayout& l, const PictureText& text,
                     PanelFacts facts, const PicturePalette& palette) {
  const double h = 0.5 * l.row;
  const double w = l.text.width;
  const auto line = [&](double row, const std::string& content) {
    draw_text(image, fitted(content, w, h, false), left_baseline(l.text, l.row, row), h, palette.ink);
  };
  if (!text.title.empty()) {
    draw_text(image, fitted(text.title, w, 0.6 * l.row, true), left_baseline(l.text, l.row, 0.0),
              0.6 * l.row, palette.ink, TextAlign::kLeft, true);
  }
  line(1.0, fmt::format("{} cube{} in {} structure{}", facts.cubes, facts.cubes == 1 ? "" : "s", facts.structures,
                        facts.structures == 1 ? "" : "s"));
  if (text.time) line(2.0, fmt::format("time  {:.2f} s", *text.time));
  if (!text.motion.empty()) line(3.0, "motion  " + text.motion);
  if (text.cost) line(4.0, fmt::format("cost  {:.3f} rad", *text.cost));
}

// A dial with the table's directions and a needle along the field azimuth, which is where
// every cube's north face points.
void draw_compass(cv::Mat& image, const PictureLayout& l, const FieldState& field,
                  const PicturePalette& palette) {
  const cv::Point2d c = l.compass_centre;
  const double radius = l.compass_radius;
  const double s = l.ui_scale;
  fill_circle(image, c, radius, palette.floor);
  draw_circle(image, c, radius, palette.ink, std::max(1.0, 1.5 * s));
  const char* names[] = {"N", "E", "S", "W"};
  for (int k = 0; k < 8; ++k) {
    const double angle = k * kPi / 4.0;  // clockwise from north in the picture
    const cv::Point2d dir(std::sin(angle), -std::cos(angle));
    const double tick = k % 2 == 0 ? 0.2 * radius : 0.1 * radius;
    draw_line(image, c + dir * radius, c + dir * (radius - tick), palette.ink, std::max(1.0, s));
    if (k % 2 == 0) {
      const double h = 0.5 * l.row;
      draw_text(image, names[k / 2], c + dir * (radius + 0.55 * l.row) + cv::Point2d(0.0, h / 2.0), h,
                palette.ink, TextAlign::kCentre, true);
    }
  }
  const cv::Point2d needle = image_direction(face_direction(Face::kNorth, field.azimuth));
  draw_arrow(image, c - needle * (0.55 * radius), c + needle * (0.82 * radius), palette.field,
             std::max(2.0, 3.0 * s), 0.32 * radius);
  fill_circle(image, c, std::max(2.0, 0.08 * radius), palette.ink);
  const double caption_y = c.y + radius + 1.65 * l.row;
  draw_text(image, "field azimuth " + fmt::format("{:.1f}", degrees(wrap_angle(field.azimuth))) + "\xC2\xB0",
            {c.x, caption_y}, 0.5 * l.row, palette.ink, TextAlign::kCentre);
}

// A side view along the field: the table, a cube resting flat or tipped onto one edge, and
// the field arrow tilted with it. South-up lifts the south side (the cube pivots on its north
// edge); north-up the opposite.
void draw_elevation(cv::Mat& image, const PictureLayout& l, Elevation elevation,
                    const PicturePalette& palette) {
  const double row = l.row;
  const cv::Rect& box = l.elevation;
  const double table_y = box.y + 2.8 * row;
  const double icon_w = 3.4 * row;
  const double cx = box.x + icon_w / 2.0;
  const double edge = 1.3 * row;
  const double s = l.ui_scale;
  draw_line(image, {box.x + 0.0, table_y}, {box.x + icon_w, table_y}, palette.ink, std::max(1.0, 1.5 * s));

  // sigma: +1 pivots on the north (right) edge, −1 on the south (left) edge.
  const double sigma = elevation == Elevation::kSouthUp ? 1.0 : -1.0;
  const double tilt = elevation == Elevation::kNeutral ? 0.0 : kIconTilt;
  const double c = std::cos(tilt);
  const double sn = std::sin(tilt);
  const cv::Point2d pivot(cx + sigma * edge / 2.0, table_y);
  const cv::Point2d along(-sigma * c, -sn);  // bottom edge, from the pivot corner
  const cv::Point2d up(sigma * sn, -c);
  const std::vector<cv::Point2d> body = {pivot, pivot + edge * along, pivot + edge * (along + up),
                                         pivot + edge * up};
  fill_convex(image, body, palette.grid);
  draw_polyline(image, body, palette.ink, std::max(1.0, 1.2 * s), true);
  // The cube's south-to-north axis, which the field lies along.
  const cv::Point2d axis(c, sigma * sn);
  const cv::Point2d centre = pivot + (edge / 2.0) * (along + up);
  const double h = 0.42 * row;
  const double reach = 0.5 * edge + 0.5 * row;  // just outside the south and north faces
  draw_text(image, "S", {cx - reach, centre.y + h / 2.0}, h, palette.ink, TextAlign::kCentre, true);
  draw_text(image, "N", {cx + reach, centre.y + h / 2.0}, h, palette.ink, TextAlign::kCentre, true);
  const cv::Point2d above = centre - cv::Point2d(0.0, 1.05 * edge);
  draw_arrow(image, above - axis * (0.9 * edge), above + axis * (0.9 * edge), palette.field,
             std::max(2.0, 2.0 * s), 0.35 * row);

  const double text_x = box.x + icon_w + 0.5 * row;
  draw_text(image, "elevation", {text_x, box.y + 1.1 * row}, 0.5 * row, palette.ink);
  draw_text(image, std::string(to_string(elevation)), {text_x, box.y + 2.1 * row}, 0.55 * row,
            palette.field, TextAlign::kLeft, true);
  const char* pivot_text = elevation == Elevation::kNeutral ? "flat on the table"
                           : elevation == Elevation::kSouthUp ? "pivots on north edge"
                                                              : "pivots on south edge";
  draw_text(image, pivot_text, {text_x, box.y + 3.0 * row}, 0.42 * row, palette.ink);
}

void draw_legend(cv::Mat& image, const PictureLayout& l, const PictureOptions& options) {
  const PicturePalette& palette = options.palette;
  const double row = l.row;
  const double h = 0.48 * row;
  const double swatch_x = l.legend.x + 0.5 * row;
  const double text_x = l.legend.x + 1.4 * row;
  const double s = l.ui_scale;
  const auto centre_of = [&](int k) { return cv::Point2d(swatch_x, l.legend.y + (k + 0.5) * row); };
  const double text_w = l.legend.x + l.legend.width - text_x;
  const auto label = [&](int k, const std::string& text) {
    draw_text(image, fitted(text, text_w, h, false), {text_x, centre_of(k).y + h / 2.0}, h, palette.ink);
  };
  const double cube_r = 0.45 * row;
  draw_cube(image, {centre_of(0), cube_r, 0.0, CubeType::kRed, -1}, options);
  label(0, "red cube: N out E and W");
  draw_cube(image, {centre_of(1), cube_r, 0.0, CubeType::kBlue, -1}, options);
  label(1, "blue cube: S out E and W");
  const double m = 0.22 * row;
  const auto magnet = [&](int k, Rgb fill) {
    const cv::Point2d c = centre_of(k);
    const std::vector<cv::Point2d> rect = {c + cv::Point2d(-1.6 * m, -m), c + cv::Point2d(1.6 * m, -m),
                                           c + cv::Point2d(1.6 * m, m), c + cv::Point2d(-1.6 * m, m)};
    fill_convex(image, rect, fill);
    draw_polyline(image, rect, palette.south_pole, 1.0, true);
  };
  magnet(2, palette.north_pole);
  label(2, "magnet: north pole out");
  magnet(3, palette.south_pole);
  label(3, "magnet: south pole out");
  const cv::Point2d reach(0.45 * row, 0.0);
  draw_line(image, centre_of(4) - reach, centre_of(4) + reach, palette.connection, std::max(2.0, 4.0 * s));
  label(4, "connection");
  draw_line(image, centre_of(5) - reach, centre_of(5), palette.red_trace, std::max(1.0, 2.0 * s));
  draw_line(image, centre_of(5), centre_of(5) + reach, palette.blue_trace, std::max(1.0, 2.0 * s));
  label(5, "cube path");
  const cv::Point2d corner(0.38 * row, 0.38 * row);
  const cv::Point2d c6 = centre_of(6);
  draw_polyline(image, {c6 - corner, {c6.x + corner.x, c6.y - corner.y}, c6 + corner, {c6.x - corner.x, c6.y + corner.y}},
                palette.highlight, std::max(2.0, 3.0 * s), true);
  label(6, "highlighted cube");
}

// A two-tone bar of a round number of millimetres, and what the picture shows.
void draw_scale(cv::Mat& image, const PictureLayout& l, const Configuration& config,
                const PicturePalette& palette) {
  const double row = l.row;
  const double ppm = l.world.pixels_per_metre;
  const double length = nice_length_at_least(0.4 * 0.9 * l.scale.width / ppm);
  const double bar = length * ppm;
  const double x0 = l.scale.x + 0.2 * row;
  const double y0 = l.scale.y + 0.9 * row;
  const double bar_h = 0.32 * row;
  for (int half = 0; half < 2; ++half) {
    const double a = x0 + half * bar / 2.0;
    fill_convex(image, {{a, y0}, {a + bar / 2.0, y0}, {a + bar / 2.0, y0 + bar_h}, {a, y0 + bar_h}},
                half == 0 ? palette.ink : palette.background);
  }
  draw_polyline(image, {{x0, y0}, {x0 + bar, y0}, {x0 + bar, y0 + bar_h}, {x0, y0 + bar_h}}, palette.ink,
                1.0, true);
  const double h = 0.46 * row;
  draw_text(image, fmt::format("{:g} mm", length * 1e3), {x0 + bar + 0.4 * row, y0 + bar_h}, h, palette.ink);

  const double r = config.cube_radius;
  const Workspace& ws = config.workspace;
  const std::string size = fmt::format("workspace {:g} x {:g} mm", ws.width * 1e3, ws.height * 1e3);
  draw_text(image, fitted(size, l.scale.width, h, false), left_baseline(l.scale, row, 1.6), h, palette.ink);
  const std::string in_radii = fmt::format("{:g} x {:g} r_C, r_C = {:g} mm", std::round(ws.width / r * 10.0) / 10.0,
                                           std::round(ws.height / r * 10.0) / 10.0, r * 1e3);
  draw_text(image, fitted(in_radii, l.scale.width, h, false), left_baseline(l.scale, row, 2.6), h, palette.ink);
}

}  // namespace

void draw_panel(cv::Mat& image, const PictureLayout& layout, const Configuration& config,
                const PictureOptions& options, const PictureText& text, PanelFacts facts) {
  const PicturePalette& palette = options.palette;
  draw_line(image, {layout.panel.x + 0.0, 0.0}, {layout.panel.x + 0.0, layout.size.height + 0.0},
            palette.grid, 1.0);
  draw_text_block(image, layout, text, facts, palette);
  draw_compass(image, layout, config.field, palette);
  draw_elevation(image, layout, config.field.elevation, palette);
  draw_legend(image, layout, options);
  draw_scale(image, layout, config, palette);
}

}  // namespace mmc::sim
