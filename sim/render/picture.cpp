#include "sim/render/picture.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "core/json_reader.hpp"
#include "sim/render/cube_drawing.hpp"
#include "sim/render/picture_panel.hpp"
#include "sim/render/png_encoder.hpp"

namespace mmc::sim {
namespace {

// Grid lines and axis labels are at least this far apart at a 1000-px-wide picture, px.
constexpr double kMinGridSpacing = 36.0;
constexpr double kMinLabelSpacing = 52.0;
// Widths and sizes in cube radii (with a floor in px so small cubes stay visible).
constexpr double kTraceWidth = 0.15;
constexpr double kBoldTraceWidth = 0.3;
constexpr double kTraceStartRadius = 0.35;
constexpr double kBondHalfLength = 0.45;  // from the touching faces into both magnets
constexpr double kBondWidth = 0.22;
constexpr double kHaloHalfSize = 1.3;
constexpr double kHaloWidth = 0.18;

void validate(const Configuration& config, const PictureOverlay& overlay) {
  if (!(config.cube_radius > 0.0)) {
    throw std::invalid_argument("render_picture: the cube radius must be positive");
  }
  const auto n = static_cast<int>(config.cubes.size());
  for (const int cube : overlay.highlighted_cubes) {
    if (cube < 0 || cube >= n) {
      throw std::invalid_argument("render_picture: highlighted cube " + std::to_string(cube) +
                                  " is not one of the " + std::to_string(n) + " cubes");
    }
  }
  if (overlay.traces.paths.size() > config.cubes.size()) {
    throw std::invalid_argument("render_picture: more traces than cubes");
  }
}

std::vector<cv::Point2d> rectangle(const cv::Rect2d& r) {
  return {r.tl(), {r.x + r.width, r.y}, r.br(), {r.x, r.y + r.height}};
}

void draw_walls_and_floor(cv::Mat& image, const PictureLayout& layout, const PicturePalette& palette) {
  const cv::Rect2d& ws = layout.workspace;
  const double w = layout.wall;
  fill_convex(image, rectangle({ws.x - w, ws.y - w, ws.width + 2 * w, ws.height + 2 * w}), palette.wall);
  fill_convex(image, rectangle(ws), palette.floor);
}

std::string millimetres(double metres) {
  return fmt::format("{:g}", metres * 1e3);
}

// Grid lines at a round number of millimetres, and their values along the south and west walls.
void draw_grid(cv::Mat& image, const PictureLayout& layout, const Workspace& workspace,
               const PicturePalette& palette) {
  const WorldToImage& world = layout.world;
  const double s = layout.ui_scale;
  const double step = nice_length_at_least(kMinGridSpacing * s / world.pixels_per_metre);
  const double step_px = world.to_pixels(step);
  const int label_every = static_cast<int>(std::ceil(kMinLabelSpacing * s / step_px));
  const int label_every_y = static_cast<int>(std::ceil(1.3 * layout.row / step_px));
  const double label_height = 0.5 * layout.row;
  const double below = layout.workspace.y + layout.workspace.height + layout.wall + 1.05 * layout.row;
  const double left = layout.workspace.x - layout.wall - 0.35 * layout.row;

  const auto columns = static_cast<int>(std::floor(workspace.width / step + 1e-9));
  for (int i = 0; i <= columns; ++i) {
    const double x = i * step;
    if (i > 0 && x < workspace.width - 1e-9 * step) {
      draw_line(image, world.to_pixel({x, 0.0}), world.to_pixel({x, workspace.height}), palette.grid, 1.0);
    }
    if (i % label_every == 0) {
      draw_text(image, millimetres(x), {world.to_pixel({x, 0.0}).x, below}, label_height,
                palette.ink, TextAlign::kCentre);
    }
  }
  const auto rows = static_cast<int>(std::floor(workspace.height / step + 1e-9));
  for (int j = 0; j <= rows; ++j) {
    const double y = j * step;
    if (j > 0 && y < workspace.height - 1e-9 * step) {
      draw_line(image, world.to_pixel({0.0, y}), world.to_pixel({workspace.width, y}), palette.grid, 1.0);
    }
    if (j % label_every_y == 0) {
      draw_text(image, millimetres(y), {left, world.to_pixel({0.0, y}).y + label_height / 2.0},
                label_height, palette.ink, TextAlign::kRight);
    }
  }
  draw_text(image, "mm", {left, below}, label_height, palette.ink, TextAlign::kRight);
}

std::vector<cv::Point2d> to_pixels(const WorldToImage& world, const std::vector<Vec2>& path) {
  std::vector<cv::Point2d> points;
  points.reserve(path.size());
  for (const Vec2& p : path) points.push_back(world.to_pixel(p));
  return points;
}

bool is_highlighted(const PictureOverlay& overlay, int cube) {
  return std::find(overlay.highlighted_cubes.begin(), overlay.highlighted_cubes.end(), cube) !=
         overlay.highlighted_cubes.end();
}

void draw_traces(cv::Mat& image, const WorldToImage& world, double r, const Configuration& config,
                 const PictureOverlay& overlay, const PicturePalette& palette) {
  const auto& paths = overlay.traces.paths;
  // Plain traces first, so highlighted ones stay on top where they cross.
  for (const bool bold : {false, true}) {
    for (std::size_t i = 0; i < paths.size(); ++i) {
      if (paths[i].size() < 2 || is_highlighted(overlay, static_cast<int>(i)) != bold) continue;
      const std::vector<cv::Point2d> points = to_pixels(world, paths[i]);
      if (bold) {
        draw_polyline(image, points, palette.highlight, std::max(2.0, kBoldTraceWidth * r), false);
        fill_circle(image, points.front(), std::max(3.0, kTraceStartRadius * r), palette.highlight);
      } else {
        const Rgb colour = config.cubes[i].type == CubeType::kRed ? palette.red_trace : palette.blue_trace;
        draw_polyline(image, points, colour, std::max(1.0, kTraceWidth * r), false);
      }
    }
  }
}

void draw_cubes(cv::Mat& image, const PictureLayout& layout, const Configuration& config,
                const PictureOptions& options) {
  const double r = layout.world.to_pixels(config.cube_radius);
  for (std::size_t i = 0; i < config.cubes.size(); ++i) {
    const CubeState& cube = config.cubes[i];
    draw_cube(image,
              {layout.world.to_pixel(cube.pose.position), r, cube.pose.theta, cube.type,
               options.label_cubes ? static_cast<int>(i) : -1},
              options);
  }
}

// A bond across the touching faces, reaching into both magnets.
void draw_connections(cv::Mat& image, const WorldToImage& world, double r,
                      const Configuration& config, const std::vector<Connection>& connections,
                      const PicturePalette& palette) {
  for (const Connection& c : connections) {
    const cv::Point2d a = world.to_pixel(config.cubes[static_cast<std::size_t>(c.a)].pose.position);
    const cv::Point2d b = world.to_pixel(config.cubes[static_cast<std::size_t>(c.b)].pose.position);
    const cv::Point2d mid = (a + b) / 2.0;
    const cv::Point2d along = (b - a) / std::max(1e-9, std::hypot(b.x - a.x, b.y - a.y));
    draw_line(image, mid - kBondHalfLength * r * along, mid + kBondHalfLength * r * along,
              palette.connection, std::max(2.0, kBondWidth * r));
  }
}

void draw_halos(cv::Mat& image, const WorldToImage& world, double r, const Configuration& config,
                const PictureOverlay& overlay, const PicturePalette& palette) {
  for (const int i : overlay.highlighted_cubes) {
    const CubeState& cube = config.cubes[static_cast<std::size_t>(i)];
    const cv::Point2d c = world.to_pixel(cube.pose.position);
    const cv::Point2d east = image_direction(face_direction(Face::kEast, cube.pose.theta));
    const cv::Point2d north = image_direction(face_direction(Face::kNorth, cube.pose.theta));
    const double h = kHaloHalfSize * r;
    draw_polyline(image,
                  {c + h * (-east - north), c + h * (east - north), c + h * (east + north),
                   c + h * (north - east)},
                  palette.highlight, std::max(2.0, kHaloWidth * r), true);
  }
}

bool ends_with_png(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".png";
}

}  // namespace

cv::Mat render_picture(const Configuration& config, const PictureOptions& options,
                       const PictureOverlay& overlay) {
  validate(config, overlay);
  const PictureLayout layout = layout_picture(config.workspace, options.width);
  const PicturePalette& palette = options.palette;
  const double r = layout.world.to_pixels(config.cube_radius);
  cv::Mat image(layout.size, CV_8UC3, to_bgr(palette.background));

  draw_walls_and_floor(image, layout, palette);
  draw_grid(image, layout, config.workspace, palette);
  draw_traces(image, layout.world, r, config, overlay, palette);
  draw_cubes(image, layout, config, options);
  const std::vector<Connection> connections = find_connections(config, options.connections);
  draw_connections(image, layout.world, r, config, connections, palette);
  draw_halos(image, layout.world, r, config, overlay, palette);

  const PanelFacts facts{static_cast<int>(config.cubes.size()),
                         static_cast<int>(find_structures(config, connections).size())};
  draw_panel(image, layout, config, options, overlay.text, facts);
  return image;
}

void write_png(const std::filesystem::path& path, const cv::Mat& image) {
  if (!ends_with_png(path)) {
    throw UserError(path.string() + ": a picture file must end in .png");
  }
  const std::vector<std::uint8_t> bytes = encode_png(image);
  write_text_file(path, {reinterpret_cast<const char*>(bytes.data()), bytes.size()});
}

}  // namespace mmc::sim
