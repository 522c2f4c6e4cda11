#include "planner/start_perturbation.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "planner/portable_random.hpp"

namespace mmc::planner {
namespace {

constexpr int kAttempts = 100;
// Nearest approach of a moved start structure to another structure's face, in cube radii: twice
// the connection tolerance's default, so the moved structure is clearly apart.
constexpr double kFaceGap = 0.5;
// Lattice neighbours of a generated start touch exactly; rounding must not call that an overlap.
constexpr double kRounding = 1e-9;

// Cubes a and b (same heading) neither overlap nor come nearer than `gap` to each other's faces:
// apart by a full edge on both axes (at most a corner touch), or by an edge plus the gap on one.
bool clear_of(const CubeState& a, const CubeState& b, double r, double gap) {
  const Vec2 d = rotate(b.pose.position - a.pose.position, -a.pose.theta).cwiseAbs();
  const double edge = 2.0 * r * (1.0 - kRounding);
  if (d.x() >= edge && d.y() >= edge) return true;
  return d.maxCoeff() >= edge + gap;
}

bool inside_walls(const CubeState& c, const Workspace& ws, double r, double clearance) {
  const double reach = clearance + r * (std::abs(std::cos(c.pose.theta)) + std::abs(std::sin(c.pose.theta)));
  const Vec2& p = c.pose.position;
  return p.x() >= reach && p.x() <= ws.width - reach && p.y() >= reach && p.y() <= ws.height - reach;
}

bool admissible(const Configuration& config, const Structure& moved, double clearance, double gap, bool check_walls) {
  const double r = config.cube_radius;
  for (const int i : moved.cubes) {
    const CubeState& cube = config.cubes[static_cast<std::size_t>(i)];
    if (check_walls && !inside_walls(cube, config.workspace, r, clearance)) return false;
    for (std::size_t j = 0; j < config.cubes.size(); ++j) {
      if (moved.contains_cube(static_cast<int>(j))) continue;
      if (!clear_of(cube, config.cubes[j], r, gap)) return false;
    }
  }
  return true;
}

// Places the cubes of `s` at their start positions moved by `by`.
void place(Configuration& config, const Configuration& start, const Structure& s, const Vec2& by) {
  for (const int i : s.cubes) {
    const auto k = static_cast<std::size_t>(i);
    config.cubes[k].pose.position = start.cubes[k].pose.position + by;
  }
}

}  // namespace

// The part of `by` that keeps every cube of `s` inside the walls; a cube already at a wall (or
// a little into it, by the contact slop) is never pushed further in, nor pulled out.
Vec2 along_walls(const Configuration& start, const Structure& s, Vec2 by) {
  const double r = start.cube_radius;
  Vec2 low(-1e300, -1e300);
  Vec2 high(1e300, 1e300);
  for (const int i : s.cubes) {
    const CubeState& c = start.cubes[static_cast<std::size_t>(i)];
    const double reach = r * (std::abs(std::cos(c.pose.theta)) + std::abs(std::sin(c.pose.theta)));
    const Vec2& p = c.pose.position;
    low = low.cwiseMax(Vec2(reach - p.x(), reach - p.y()));
    high = high.cwiseMin(Vec2(start.workspace.width - reach - p.x(), start.workspace.height - reach - p.y()));
  }
  low = low.cwiseMin(Vec2::Zero());
  high = high.cwiseMax(Vec2::Zero());
  return by.cwiseMax(low).cwiseMin(high);
}

struct Draw {
  double max_displacement = 0.0;
  double wall_clearance = 0.0;  // m
  double face_gap = 0.0;        // m
  bool along_walls = false;
};

Configuration perturb(const Configuration& start, const Draw& draw, std::uint64_t seed,
                      const ConnectionTolerance& tolerance) {
  Configuration result = start;
  if (draw.max_displacement == 0.0) return result;
  std::mt19937_64 rng(seed);
  for (const Structure& s : find_structures(start, tolerance)) {
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
      // Uniform over the disc: the radius goes with the square root of a uniform draw.
      const double radius = draw.max_displacement * std::sqrt(uniform_unit(rng));
      const double angle = uniform_real(rng, -kPi, kPi);
      Vec2 by = radius * Vec2(std::cos(angle), std::sin(angle));
      if (draw.along_walls) by = along_walls(start, s, by);
      place(result, start, s, by);
      if (admissible(result, s, draw.wall_clearance, draw.face_gap, !draw.along_walls)) break;
      place(result, start, s, Vec2::Zero());
    }
  }
  return result;
}

Configuration perturb_start(const Configuration& start, double max_displacement, double wall_clearance,
                            std::uint64_t seed, const ConnectionTolerance& tolerance) {
  return perturb(start, {max_displacement, wall_clearance, kFaceGap * start.cube_radius, false}, seed, tolerance);
}

Configuration perturb_state(const Configuration& state, double max_displacement, std::uint64_t seed,
                            const ConnectionTolerance& tolerance) {
  return perturb(state, {max_displacement, 0.0, 0.0, true}, seed, tolerance);
}

}  // namespace mmc::planner
