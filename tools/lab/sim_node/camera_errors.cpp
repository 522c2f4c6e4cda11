#include "tools/lab/sim_node/camera_errors.hpp"

#include "planner/portable_random.hpp"

namespace mmc::sim_node {

CameraErrors::CameraErrors(const lab::CameraErrors& errors) : errors_(errors), rng_(errors.seed) {}

void CameraErrors::record(double time, const Configuration& table) {
  history_.emplace_back(time, table);
  // Keep the states within the latency of the newest, and the newest before that boundary.
  while (history_.size() > 1 && history_[1].first <= time - errors_.latency) history_.pop_front();
}

SeenTable CameraErrors::frame(double now, const Configuration& table) {
  SeenTable seen{table, {}, now};
  if (has_latency() && !history_.empty()) {
    const auto shown = [&] {
      for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
        if (it->first <= now - errors_.latency) return it;
      }
      return std::prev(history_.rend());
    }();
    seen.time = shown->first;
    seen.config = shown->second;
  }
  seen.hidden.assign(seen.config.cubes.size(), false);
  for (std::size_t i = 0; i < seen.config.cubes.size(); ++i) {
    CubeState& c = seen.config.cubes[i];
    if (errors_.pose_noise > 0.0) {
      const double dx = planner::standard_normal(rng_);
      c.pose.position += errors_.pose_noise * Vec2(dx, planner::standard_normal(rng_));
    }
    if (errors_.dropped > 0.0) seen.hidden[i] = planner::uniform_unit(rng_) < errors_.dropped;
  }
  return seen;
}

}  // namespace mmc::sim_node
