#include "tools/lab/sim_node/table_camera.hpp"

#include <algorithm>

namespace mmc::sim_node {

TableCamera::TableCamera(const lab::SimCamera& camera, const vision::TagTable& tags,
                         const std::vector<vision::ReferenceTag>& references)
    : camera_(sim::PinholeCamera::overhead(camera.spec)), family_(tags.family), effects_(camera.effects) {
  for (const vision::CubeTag& c : tags.cubes) scene_.cube_tags.push_back(c.tag);
  for (const vision::ReferenceTag& r : references) scene_.table_tags.push_back({r.id, r.pose, r.size});
}

cv::Mat TableCamera::render(const Configuration& config, std::uint64_t noise_seed, const std::vector<bool>& hidden) const {
  sim::ImagingEffects effects = effects_;
  effects.noise_seed = noise_seed;
  if (std::find(hidden.begin(), hidden.end(), true) == hidden.end()) {
    return sim::render_camera_frame(config, camera_, family_.family(), scene_, effects);
  }
  sim::CameraScene scene = scene_;
  for (std::size_t i = 0; i < hidden.size() && i < scene.cube_tags.size(); ++i) {
    if (hidden[i]) scene.cube_tags[i] = -1;
  }
  return sim::render_camera_frame(config, camera_, family_.family(), scene, effects);
}

}  // namespace mmc::sim_node
