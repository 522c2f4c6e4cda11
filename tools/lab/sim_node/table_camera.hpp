#pragma once
// What the lab's overhead camera sees of the simulated table: the lab's camera model, the tag
// of each cube from the tag table the vision node reads, and the fixed reference tags of the
// calibration lying around the walls (sim/render/camera_frame.hpp renders them). The vision node then
// sees exactly what it would see of real cubes under that camera.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "core/configuration.hpp"
#include "sim/render/camera_frame.hpp"
#include "sim/render/camera_model.hpp"
#include "tools/lab/config/lab_config.hpp"
#include "vision/cube_poses.hpp"
#include "vision/table_calibration.hpp"
#include "vision/tag_family.hpp"

namespace mmc::sim_node {

class TableCamera {
 public:
  TableCamera(const lab::SimCamera& camera, const vision::TagTable& tags,
              const std::vector<vision::ReferenceTag>& references);

  /// An 8-bit grey frame of `config`; the sensor noise comes from `noise_seed`. Cubes marked in
  /// `hidden` show no tag (a missed detection).
  cv::Mat render(const Configuration& config, std::uint64_t noise_seed, const std::vector<bool>& hidden = {}) const;

 private:
  sim::PinholeCamera camera_;
  vision::TagFamily family_;
  sim::CameraScene scene_;
  sim::ImagingEffects effects_;
};

}  // namespace mmc::sim_node
