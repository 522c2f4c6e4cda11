#include "tools/sim_node/simulated_table.hpp"

#include <algorithm>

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
  for (CubeState& c : moved.cubes) c.velocity = Twist2{};
  time_offset_ = time();
  sim_ = sim::Simulator(moved, params_);
  disturbed_ = true;
  log_ << "sim-node: disturbance at t = " << time_offset_ << " s: cube " << joined.b << " pulled "
       << distance * 1e3 << " mm away from cube " << joined.a << std::endl;
}

}  // namespace mmc::sim_node
