#include "tools/lab/daemon/tracked_state.hpp"

#include <algorithm>
#include <vector>

#include <fmt/format.h>

#include "tools/lab/lcm_bridge/convert.hpp"

namespace mmc::mmcd {

TrackedState tracked_state(const workspace_state_t& message, std::size_t lab_cubes) {
  const Configuration all = lcm_bridge::configuration_from_lcm(message);
  std::vector<std::optional<CubeState>> by_id(lab_cubes);
  std::size_t seen = 0;
  TrackedState s;
  for (std::size_t k = 0; k < message.cubes.size(); ++k) {
    const cube_state_t& c = message.cubes[k];
    if (c.id < 0 || static_cast<std::size_t>(c.id) >= lab_cubes || by_id[static_cast<std::size_t>(c.id)]) continue;
    by_id[static_cast<std::size_t>(c.id)] = all.cubes[k];
    ++s.tracked;
    if (c.misses == 0) ++seen;
  }
  s.seq = message.seq;
  s.config = all;
  s.config.cubes.clear();
  for (const std::optional<CubeState>& c : by_id) {
    if (c) s.config.cubes.push_back(*c);
  }
  s.shapes = lcm_bridge::shapes_from_lcm(message);
  s.complete = seen == lab_cubes;
  return s;
}

StabilityWatch::StabilityWatch(std::size_t lab_cubes, int states, double distance)
    : lab_cubes_(lab_cubes), states_(states), distance_(distance) {}

void StabilityWatch::restart() {
  previous_.reset();
  run_ = 0;
  waiting_for_ = "no state from the vision node yet";
}

bool StabilityWatch::add(const TrackedState& state) {
  if (!state.complete) {
    waiting_for_ = fmt::format("the vision node tracks {} of {} cubes", state.tracked, lab_cubes_);
    previous_.reset();
    run_ = 0;
    return false;
  }
  double moved = 0.0;
  if (previous_) {
    for (std::size_t i = 0; i < lab_cubes_; ++i) {
      moved = std::max(moved, (state.config.cubes[i].pose.position - previous_->config.cubes[i].pose.position).norm());
    }
  }
  const bool same_shapes = previous_ && state.shapes == previous_->shapes;
  const bool continues = same_shapes && moved <= distance_;
  run_ = continues ? run_ + 1 : 1;
  if (previous_ && !same_shapes) {
    waiting_for_ = "the structures keep changing";
  } else if (previous_ && !continues) {
    waiting_for_ = fmt::format("cubes still move ({:.2f} r_C between states)", moved / state.config.cube_radius);
  } else {
    waiting_for_ = fmt::format("{} of {} steady states", run_, states_);
  }
  previous_ = state;
  return run_ >= states_;
}

}  // namespace mmc::mmcd
