#pragma once
// Synthetic overhead camera frames: what the lab's camera would see of a configuration, with an
// AprilTag on top of every cube, for the vision and hardware-in-the-loop tests.
//
// The scene is the table (inside the walls) and its surroundings, each cube a box of edge
// 2·r_C standing on the table with its tag printed on the top face (the tag's up toward the
// cube's north face), optional fixed tags lying flat on the table (the references a camera
// calibration is fitted to), and optional occluders over chosen tags (a tweezer, a shadow).
// Surfaces are anti-aliased by supersampling each pixel, and the camera's lens distortion (if
// any) is applied by resampling. The imaging chain then applies an illumination gradient, lens
// blur (Gaussian) and sensor noise (Gaussian, from an explicit seed), and quantises to 8-bit
// grey. The same inputs give the same image, bit for bit.

#include <cstdint>
#include <vector>

#include <apriltag/apriltag.h>
#include <opencv2/core.hpp>

#include "core/configuration.hpp"
#include "sim/render/camera_model.hpp"

namespace mmc::sim {

/// A tag lying flat on the table at a known pose (a calibration reference).
struct TableTag {
  int id = 0;
  Pose2 pose;         // centre on the table; theta turns the tag's up away from north
  double size = 0.0;  // edge of the detection quad, m (AprilTag's "tag size")
};

/// Covers the west part of a cube's top face, hiding that fraction of its tag.
struct TagOcclusion {
  int cube = 0;
  double fraction = 1.0;  // 0..1 of the top face's width, from its west edge
};

/// Draws a cube's tag with some code bits inverted (bit k of the mask is code bit k).
struct TagCorruption {
  int cube = 0;
  std::uint64_t flipped_bits = 0;
};

struct CameraScene {
  /// Tag id on top of each configuration cube, in cube order; −1 draws no tag.
  std::vector<int> cube_tags;
  /// Printed width of a cube's tag (all total_width cells) over the cube's edge.
  double tag_fraction = 1.0;
  std::vector<TableTag> table_tags;
  std::vector<TagOcclusion> occlusions;
  std::vector<TagCorruption> corruptions;
};

/// Grey levels (0..255 before illumination and noise) of the scene's surfaces.
struct SceneShades {
  double table = 150.0;
  double outside = 70.0;  // beyond the walls
  double cube_side = 90.0;
  double white = 235.0;   // white tag cells and the rest of a cube's top face
  double black = 20.0;
  double occluder = 45.0;
};

struct ImagingEffects {
  /// Light falls linearly by this fraction across the image along `illumination_direction`
  /// (rad in the image plane, 0 = to the right): 0.3 gives full light on one side, 70 % on the
  /// other.
  double illumination_drop = 0.3;
  double illumination_direction = 0.0;
  double blur_sigma_px = 0.8;  // lens blur; 0 for none
  double noise_sigma = 3.0;    // grey levels; 0 for none
  std::uint64_t noise_seed = 1;
  int supersampling = 4;  // samples per pixel along each axis
};

/// Renders `config` as seen by `camera`: an 8-bit grey image (CV_8UC1) of the camera's size.
/// Tags are drawn from `family`'s code bits. Throws mmc::UserError when a tag id is not in the
/// family or the scene names a cube the configuration does not have.
cv::Mat render_camera_frame(const Configuration& config, const PinholeCamera& camera,
                            const apriltag_family_t& family, const CameraScene& scene,
                            const ImagingEffects& effects = {}, const SceneShades& shades = {});

/// Where the centre of cube `cube`'s top face appears in the image (OpenCV pixel convention).
Vec2 cube_top_center_in_image(const Configuration& config, const PinholeCamera& camera, int cube);

}  // namespace mmc::sim
