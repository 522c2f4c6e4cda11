#pragma once
// A synthetic lab for the vision tests and benchmark: a camera 0.3 m above a 70 × 54 mm walled
// table of 1 mm cubes (edge 2 mm, about 32 px in a 1280 × 1024 frame, so the tags' detection
// quads are about 26 px across), six reference tags around the walls, and random
// configurations of 12–20 cubes in singles and small polyominoes, all turned near one field
// azimuth. Everything comes from an explicit seed.

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/configuration.hpp"
#include "sim/render/camera_frame.hpp"
#include "sim/render/camera_model.hpp"
#include "vision/table_calibration.hpp"
#include "vision/tag_family.hpp"
#include "vision/vision_pipeline.hpp"

namespace mmc::testing {

struct LabOptions {
  int cubes = 16;
  std::uint64_t seed = 1;
  double tilt = 0.05;  // rad, the camera looks slightly north
  double yaw = 0.03;   // rad
  sim::LensDistortion distortion{};
  std::string family = "tag36h11";
};

class SyntheticLab {
 public:
  explicit SyntheticLab(const LabOptions& options);

  /// The cubes' real poses.
  const Configuration& truth() const { return truth_; }
  const sim::PinholeCamera& camera() const { return camera_; }
  const vision::TagFamily& family() const { return family_; }
  /// Cube i carries tag i.
  const vision::TagTable& tag_table() const { return tag_table_; }
  const std::vector<vision::ReferenceTag>& references() const { return references_; }
  /// Every cube's tag and the reference tags, nothing hidden.
  sim::CameraScene scene() const;

  /// A frame of `config` with the default imaging effects (blur 0.8 px, noise σ 3, a 30 %
  /// illumination gradient) and the given noise seed.
  cv::Mat render(const Configuration& config, const sim::CameraScene& scene,
                 std::uint64_t noise_seed = 1) const;
  cv::Mat render() const { return render(truth_, scene()); }

  /// The calibration fitted to the reference tags of a rendered frame, with the camera's true
  /// matrix (and distortion, when `with_lens_distortion`) as the lens model.
  vision::CalibrationFit calibrate(bool with_lens_distortion = true) const;
  /// A pipeline configuration for this lab with `calibration` and default parameters.
  vision::PipelineConfig pipeline_config(const vision::CalibrationFit& calibration) const;

 private:
  Configuration truth_;
  sim::PinholeCamera camera_;
  vision::TagFamily family_;
  vision::TagTable tag_table_;
  std::vector<vision::ReferenceTag> references_;
};

/// `cubes` cubes in random singles and polyominoes inside `workspace` (cube radius r), each
/// structure turned within ±3° of a random field azimuth, structures at least one cube edge
/// apart.
Configuration random_configuration(int cubes, std::uint64_t seed, const Workspace& workspace, double r);

/// A lens model for the vision side from a simulated camera.
vision::LensModel lens_of(const sim::PinholeCamera& camera, bool with_distortion);

}  // namespace mmc::testing
