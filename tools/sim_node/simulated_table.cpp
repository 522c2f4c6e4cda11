#include "tools/sim_node/simulated_table.hpp"

#include <algorithm>
#include <limits>

#include "core/cube.hpp"

namespace mmc::sim_node {

SimulatedTable::SimulatedTable(const Configuration& start, const sim::SimParams& params, Disturbance disturbance,
                               std::ostream& log)
    : params_(params), sim_(start, params), disturbance_(disturbance), log_(log) {}

void SimulatedTable::set_field(const FieldState& field) { sim_.set_field(field); }

std::int64_t SimulatedTable::advance_to(double time, const std::function<void()>& on_step) {
  std::int64_t steps = 0;
  while (this->time() < time) {
    step();
    if (on_step) on_step();
    ++steps;
  }
  return steps;
}

void SimulatedTable::step() {
  sim_.step();
  ++steps_;
  if (!disturbance_.separate_first_join || disturbed_) return;
  for (const sim::ConnectionEvent& e : sim_.take_connection_events()) {
    if (!e.made) continue;
    separate(e.connection, *disturbance_.separate_first_join);
    return;
  }
}

// A hand (or a tweezer) pulls one cube away: the world is reloaded from a moved snapshot, so
// the bond is gone and the cube rests at its new place.
void SimulatedTable::separate(const Connection& joined, double distance) {
  Configuration moved = sim_.snapshot();
  const double r = moved.cube_radius;
  CubeState& cube = moved.cubes[static_cast<std::size_t>(joined.b)];
  const Vec2 away = face_direction(joined.face_a, moved.cubes[static_cast<std::size_t>(joined.a)].pose.theta);
  const Vec2 target = cube.pose.position + distance * away;
  const double margin = 2.0 * r;  // a turned cube reaches √2·r from its centre
  cube.pose.position = {std::clamp(target.x(), margin, moved.workspace.width - margin),
                        std::clamp(target.y(), margin, moved.workspace.height - margin)};
  reload(std::move(moved));
  disturbed_ = true;
  log_ << "sim-node: disturbance at t = " << time_offset_ << " s: cube " << joined.b << " pulled "
       << distance * 1e3 << " mm away from cube " << joined.a << std::endl;
}

void SimulatedTable::pull_apart(const std::vector<int>& cubes) {
  Configuration moved = sim_.snapshot();
  const double r = moved.cube_radius;
  const double reach = params_.magnet.critical_distance * r;
  const double margin = 2.0 * r;
  for (const int index : cubes) {
    CubeState& cube = moved.cubes[static_cast<std::size_t>(index)];
    // The free spot on an r-grid nearest to where the cube is; failing one, the loneliest.
    const auto nearest_other = [&](Vec2 p) {
      double d = std::numeric_limits<double>::infinity();
      for (const CubeState& other : moved.cubes) {
        if (&other != &cube) d = std::min(d, (other.pose.position - p).norm());
      }
      return d;
    };
    Vec2 best = cube.pose.position;
    double best_key = std::numeric_limits<double>::infinity();
    for (double x = margin; x <= moved.workspace.width - margin; x += r) {
      for (double y = margin; y <= moved.workspace.height - margin; y += r) {
        const Vec2 p{x, y};
        const double lonely = nearest_other(p);
        // Free spots rank by distance from the cube (all below 1e6 m); others after them, loneliest first.
        const double key = lonely > reach + r ? (p - cube.pose.position).norm() : 1e6 - lonely;
        if (key < best_key) {
          best_key = key;
          best = p;
        }
      }
    }
    cube.pose.position = best;
  }
  reload(std::move(moved));
  ++hand_separations_;
  log_ << "sim-node: the hand pulled " << cubes.size() << " cubes apart at t = " << time_offset_ << " s" << std::endl;
}

void SimulatedTable::reload(Configuration moved) {
  for (CubeState& c : moved.cubes) c.velocity = Twist2{};
  time_offset_ = time();
  sim_ = sim::Simulator(moved, params_);
}

}  // namespace mmc::sim_node
