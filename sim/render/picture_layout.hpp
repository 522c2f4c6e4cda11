#pragma once
// Where everything goes in a configuration picture, computed once from the workspace and the
// requested image width.
//
//   +------------------------------------------+-------------+
//   |   axis labels (mm)   walls               | text        |
//   |   +==============================+       | compass     |
//   |   ||  workspace, grid, cubes    ||       | elevation   |
//   |   +==============================+       | legend      |
//   |                                          | scale bar   |
//   +------------------------------------------+-------------+
//
// The workspace fills the width left of the side panel (pixels per metre follow from that),
// and the height follows from the workspace's aspect ratio, rounded up to an even number of
// pixels (MPEG-4 video needs even frame sizes, so pick an even width for .mp4). Text and line
// sizes scale with the width (never below 0.75 of a 1000-px picture's, to stay legible), so a
// picture looks the same at any resolution. Every frame of a video of one workspace has the
// same layout.

#include <opencv2/core/types.hpp>

#include "core/configuration.hpp"
#include "sim/render/world_to_image.hpp"

namespace mmc::sim {

/// Picture widths the layout supports, px (the largest within kMaxImageSide).
inline constexpr int kMinPictureWidth = 640;
inline constexpr int kMaxPictureWidth = 8000;

struct PictureLayout {
  cv::Size size;             // the whole image
  double ui_scale = 1.0;     // text and line sizes relative to a 1000-px-wide picture
  double row = 22.0;         // height of one line of panel text, px
  WorldToImage world;        // workspace plane -> pixels
  cv::Rect2d workspace;      // the area inside the walls, px
  double wall = 10.0;        // wall thickness drawn outside the workspace, px
  cv::Rect panel;            // the side panel
  cv::Rect text;             // title, time, motion and cost lines
  cv::Point2d compass_centre;
  double compass_radius = 40.0;
  cv::Rect elevation;        // side view of a cube showing the field elevation
  cv::Rect legend;
  cv::Rect scale;            // scale bar and workspace facts
};

/// The layout of a picture `width` pixels wide of `workspace`. Very tall workspaces are
/// scaled down so the image stays about 1.5 × `width` high at most, and never higher than
/// kMaxImageSide (core/image_size.hpp). Throws std::invalid_argument for a width outside
/// [kMinPictureWidth, kMaxPictureWidth] or an empty workspace.
PictureLayout layout_picture(const Workspace& workspace, int width);

/// The "nice" length 1, 2 or 5 × 10^k (in the unit of `at_least`) that is ≥ `at_least` > 0.
double nice_length_at_least(double at_least);

}  // namespace mmc::sim
