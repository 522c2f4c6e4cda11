#include "tools/lab/sim_node/simulated_table.hpp"

#include <algorithm>
#include <cmath>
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

namespace {

// Where an operator's hand puts a group of cubes (one cube, or a structure moved whole): the
// translation on an r-grid, keeping the group inside the walls, that leaves every cube of the
// group farther than magnet reach plus a cube radius from every other cube and is the shortest;
// failing one, the one whose nearest other cube is farthest. With `anew` (the group is free
// already, and moving it is the point), a free translation of at least two cube widths that
// brings the group nearest the middle of the table, away from the walls.
Vec2 free_offset(const Configuration& c, const std::vector<int>& group, double reach, bool anew) {
  const double r = c.cube_radius;
  const double margin = 2.0 * r;  // a turned cube reaches √2·r from its centre
  double low_x = -1e9, high_x = 1e9, low_y = -1e9, high_y = 1e9;
  for (const int i : group) {
    const Vec2 p = c.cubes[static_cast<std::size_t>(i)].pose.position;
    low_x = std::max(low_x, margin - p.x());
    high_x = std::min(high_x, c.workspace.width - margin - p.x());
    low_y = std::max(low_y, margin - p.y());
    high_y = std::min(high_y, c.workspace.height - margin - p.y());
  }
  const auto in_group = [&](std::size_t k) { return std::find(group.begin(), group.end(), static_cast<int>(k)) != group.end(); };
  Vec2 centroid = Vec2::Zero();
  for (const int i : group) centroid += c.cubes[static_cast<std::size_t>(i)].pose.position / static_cast<double>(group.size());
  const Vec2 middle{c.workspace.width / 2.0, c.workspace.height / 2.0};
  Vec2 best{0.0, 0.0};
  double best_key = std::numeric_limits<double>::infinity();
  for (double dx = std::ceil(low_x / r) * r; dx <= high_x; dx += r) {
    for (double dy = std::ceil(low_y / r) * r; dy <= high_y; dy += r) {
      const Vec2 d{dx, dy};
      double lonely = std::numeric_limits<double>::infinity();
      for (const int i : group) {
        const Vec2 p = c.cubes[static_cast<std::size_t>(i)].pose.position + d;
        for (std::size_t k = 0; k < c.cubes.size(); ++k) {
          if (!in_group(k)) lonely = std::min(lonely, (c.cubes[k].pose.position - p).norm());
        }
      }
      // Free offsets rank by length, or anew by how far from the middle they leave the group (all
      // below 1e6 m); the others after them, loneliest first.
      const bool free = lonely > reach + r && (!anew || d.norm() >= 4.0 * r);
      const double key = !free ? 1e6 - lonely : anew ? (centroid + d - middle).norm() : d.norm();
      if (key < best_key) {
        best_key = key;
        best = d;
      }
    }
  }
  return best;
}

}  // namespace

void SimulatedTable::pull_apart(const std::vector<int>& cubes, bool whole) {
  Configuration moved = sim_.snapshot();
  const double reach = params_.magnet.critical_distance * moved.cube_radius;
  std::vector<std::vector<int>> groups;
  if (whole) {
    for (const Structure& st : sim_.structures()) {
      const bool named = std::any_of(st.cubes.begin(), st.cubes.end(), [&](int i) {
        return std::find(cubes.begin(), cubes.end(), i) != cubes.end();
      });
      if (named) groups.push_back(st.cubes);
    }
  } else {
    for (const int i : cubes) groups.push_back({i});
  }
  for (const std::vector<int>& group : groups) {
    // A structure asked to be moved whole that is free already is set down somewhere new.
    const bool anew = whole && free_offset(moved, group, reach, false).norm() < 0.5 * moved.cube_radius;
    const Vec2 d = free_offset(moved, group, reach, anew);
    for (const int i : group) moved.cubes[static_cast<std::size_t>(i)].pose.position += d;
  }
  reload(std::move(moved));
  ++hand_separations_;
  log_ << "sim-node: the hand " << (whole ? "moved " + std::to_string(groups.size()) + " structures apart"
                                          : "pulled " + std::to_string(cubes.size()) + " cubes apart")
       << " at t = " << time_offset_ << " s" << std::endl;
}

void SimulatedTable::reload(Configuration moved) {
  for (CubeState& c : moved.cubes) c.velocity = Twist2{};
  time_offset_ = time();
  sim_ = sim::Simulator(moved, params_);
}

}  // namespace mmc::sim_node
