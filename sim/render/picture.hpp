#pragma once
// Pictures of a workspace configuration, for people reading simulations and plans.
//
// A picture shows the walls, a millimetre grid with axis labels, every cube as a square
// coloured by type (red / blue) with its four magnets (white = north pole out, black = south
// pole out), the connections between cubes (green bonds across the touching faces, from
// core/structures.hpp), optional traces of the cubes' paths and highlighted cubes, and a side
// panel with text (title, time, motion, cost), a field compass (azimuth), a side view of the
// elevation, a legend and a scale bar. Geometry comes from sim/render/picture_layout.hpp.
//
//   PictureOptions options;
//   options.width = 1200;
//   write_png("final.png", render_picture(config, options));

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/configuration.hpp"
#include "core/structures.hpp"
#include "sim/render/antialiased_draw.hpp"
#include "sim/render/cube_traces.hpp"
#include "sim/render/picture_layout.hpp"

namespace mmc::sim {

struct PicturePalette {
  Rgb background{255, 255, 255};
  Rgb floor{246, 245, 240};       // the workspace inside the walls
  Rgb grid{224, 224, 218};
  Rgb wall{84, 86, 92};
  Rgb ink{33, 33, 36};            // text, outlines, scale bar
  Rgb red_cube{214, 62, 58};
  Rgb blue_cube{48, 104, 200};
  Rgb red_outline{122, 28, 26};
  Rgb blue_outline{20, 50, 112};
  Rgb north_pole{252, 252, 250};
  Rgb south_pole{28, 28, 30};
  Rgb connection{38, 190, 84};
  Rgb red_trace{232, 150, 146};
  Rgb blue_trace{140, 170, 226};
  Rgb highlight{255, 150, 0};
  Rgb field{150, 40, 160};        // the compass needle and elevation arrow
};

struct PictureOptions {
  int width = 1000;             // image width, px; the height follows from the workspace
  double magnet_ratio = 0.75;   // r_M / r_C: how far from the centre the magnets sit
  bool label_cubes = true;      // cube indices, where cubes are large enough to carry them
  ConnectionTolerance connections;  // what counts as connected (core/structures.hpp)
  PicturePalette palette;
};

/// The panel's text; empty fields are left out.
struct PictureText {
  std::string title;
  std::optional<double> time;  // s
  std::string motion;          // for example core describe(motion)
  std::optional<double> cost;  // rad, the plan cost so far
};

/// What a picture shows beyond the configuration itself.
struct PictureOverlay {
  PictureText text;
  CubeTraces traces;
  std::vector<int> highlighted_cubes;  // drawn with a halo, their traces in bold
};

/// Renders `config` as an 8-bit BGR image of layout_picture(config.workspace, width).size.
/// Throws std::invalid_argument for a bad width or cube radius, a highlighted cube index out
/// of range, or more traces than cubes.
cv::Mat render_picture(const Configuration& config, const PictureOptions& options = {},
                       const PictureOverlay& overlay = {});

/// Writes `image` as PNG, atomically (temporary file and rename). Throws UserError if `path`
/// does not end in ".png" or cannot be written, naming the file.
void write_png(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace mmc::sim
