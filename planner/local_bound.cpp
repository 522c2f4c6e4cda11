#include "planner/local_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/structures.hpp"

namespace mmc::planner {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// What the argument needs of one structure, in r_C.
struct Party {
  Vec2 center = Vec2::Zero();
  Vec2 axis = Vec2::Zero();  // pivot axis, world
  double reach = 0.0;        // ρ: farthest cube centre from the centre of mass
  double wall_gap = 0.0;     // how far the centre of mass must walk before a wall can act on it
};

Party party_of(const Structure& s, const Configuration& c) {
  const double r = c.cube_radius;
  Party p;
  p.center = s.center_of_mass(r) / r;
  p.axis = rotate(s.shape.pivot_axis(r), s.frame.theta) / r;
  for (const int cube : s.cubes) {
    p.reach = std::max(p.reach, (c.cubes[static_cast<std::size_t>(cube)].pose.position / r - p.center).norm());
  }
  const double wall = std::min({p.center.x(), c.workspace.width / r - p.center.x(), p.center.y(),
                                c.workspace.height / r - p.center.y()});
  p.wall_gap = std::max(0.0, wall - (p.reach + std::numbers::sqrt2));
  return p;
}

// The least total of a quantity (cost or steps) that covers `distance`, walking at `free_rate`
// per unit without a wall, or first spending `to_wall` to reach one and `wall_rate` after.
double least(double distance, double free_rate, double to_wall, double wall_rate) {
  if (distance <= 0.0) return 0.0;
  const double without_wall = free_rate > 0.0 ? distance / free_rate : kInfinity;
  const double with_wall = to_wall + std::max(0.0, distance - to_wall * free_rate) / wall_rate;
  return std::min(without_wall, with_wall);
}

}  // namespace

LocalBound local_lower_bound(const Configuration& start, const LocalRequest& request, double alpha_max,
                             const sim::SimParams& sim_params) {
  const auto n = static_cast<int>(start.cubes.size());
  if (request.cube_a < 0 || request.cube_a >= n || request.cube_b < 0 || request.cube_b >= n) return {};
  const std::vector<Structure> structures = find_structures(start, sim_params.connection);
  const int ia = structure_of(structures, request.cube_a);
  const int ib = structure_of(structures, request.cube_b);
  if (ia == ib) return {};
  const Party a = party_of(structures[static_cast<std::size_t>(ia)], start);
  const Party b = party_of(structures[static_cast<std::size_t>(ib)], start);

  LocalBound bound;
  const double free_zone = a.reach + b.reach + sim_params.magnet.critical_distance;
  bound.distance = std::max(0.0, (b.center - a.center).norm() - free_zone);
  const double u = kWalkMargin * (a.axis - b.axis).norm();
  const double a_max = kWalkMargin * std::max(a.axis.norm(), b.axis.norm());
  const double corners = a.reach + b.reach + 2.0 * std::numbers::sqrt2;  // R_A + R_B
  bound.needs_wall = u < 1e-9;

  // Cost: per radian a cycle moves at most half of its length factor, a rotation R_A + R_B.
  const double cost_to_wall = std::min(a.wall_gap / (0.5 * kWalkMargin * a.axis.norm()),
                                       b.wall_gap / (0.5 * kWalkMargin * b.axis.norm()));
  bound.cost = least(bound.distance, 0.5 * u, cost_to_wall, std::max({0.5 * u, 0.5 * a_max, corners}));

  if (alpha_max == 0.0) return bound;  // no walk: no step bound
  // Steps: per cycle at most 2·sin(α_max/2) times the length factor, per rotation R_A + R_B.
  const double chord = 2.0 * std::sin(0.5 * std::abs(alpha_max));
  const double cycles_to_wall = std::min(std::ceil(a.wall_gap / (chord * kWalkMargin * a.axis.norm())),
                                         std::ceil(b.wall_gap / (chord * kWalkMargin * b.axis.norm())));
  const double steps = least(bound.distance, chord * u, cycles_to_wall, std::max({chord * u, chord * a_max, corners}));
  bound.steps = std::isfinite(steps) ? static_cast<int>(std::ceil(steps - 1e-9)) : 0;
  return bound;
}

}  // namespace mmc::planner
