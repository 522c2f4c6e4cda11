#include "planner/alignment.hpp"

#include <cmath>

namespace mmc::planner {
namespace {

double angular_error(const AlignmentGoal& goal, double beta) {
  const Vec2 v = aim_vector_after(goal, beta);
  if (v.squaredNorm() == 0.0) return 0.0;
  const Vec2 local = rotate(v, -(goal.azimuth + beta));
  return std::abs(wrap_angle(heading_of(local) - heading_of(goal.direction)));
}

}  // namespace

Vec2 aim_vector_after(const AlignmentGoal& goal, double beta) {
  const Vec2 a = goal.center_a + rotate(goal.cube_a - goal.center_a, beta);
  const Vec2 b = goal.center_b + rotate(goal.cube_b - goal.center_b, beta);
  return b + rotate(goal.aim_offset, goal.azimuth + beta) - a;
}

Alignment best_alignment(const AlignmentGoal& goal) {
  // A coarse scan finds the basin, golden-section search polishes it.
  constexpr int kSamples = 180;
  double best_beta = 0.0;
  double best_error = angular_error(goal, 0.0);
  for (int k = 1 - kSamples / 2; k <= kSamples / 2; ++k) {
    const double beta = 2.0 * kPi * k / kSamples;
    const double e = angular_error(goal, beta);
    if (e < best_error - 1e-12 || (std::abs(e - best_error) <= 1e-12 && std::abs(beta) < std::abs(best_beta))) {
      best_error = e;
      best_beta = beta;
    }
  }
  const double step = 2.0 * kPi / kSamples;
  double lo = best_beta - step;
  double hi = best_beta + step;
  const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int iteration = 0; iteration < 40; ++iteration) {
    const double m1 = hi - golden * (hi - lo);
    const double m2 = lo + golden * (hi - lo);
    if (angular_error(goal, m1) < angular_error(goal, m2)) hi = m2;
    else lo = m1;
  }
  const double polished = 0.5 * (lo + hi);
  if (angular_error(goal, polished) < best_error) best_beta = polished;
  const double beta = wrap_angle(best_beta);
  return {beta, angular_error(goal, beta), aim_vector_after(goal, beta)};
}

}  // namespace mmc::planner
