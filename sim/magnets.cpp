#include "sim/magnets.hpp"

#include <algorithm>

namespace mmc::sim {
std::array<Magnet, 4> cube_magnets(CubeType type, const Pose2& pose, double offset) {
  return cube_magnets(type, pose.position, face_direction(Face::kNorth, pose.theta), offset);
}

std::array<Magnet, 4> cube_magnets(CubeType type, const Vec2& center, const Vec2& north, double offset) {
  const Vec2 east(north.y(), -north.x());
  const std::array<Vec2, 4> normals = {north, east, -north, -east};  // N, E, S, W
  std::array<Magnet, 4> magnets;
  for (std::size_t k = 0; k < kAllFaces.size(); ++k) {
    const double sign = magnet_pole(type, kAllFaces[k]) == Pole::kNorth ? 1.0 : -1.0;
    magnets[k] = {center + offset * normals[k], sign * normals[k]};
  }
  return magnets;
}

Vec2 dipole_force(const Magnet& a, const Magnet& b, double strength, double min_separation) {
  const Vec2 d = b.position - a.position;
  const double r = std::max(d.norm(), min_separation);
  const Vec2 u = d.squaredNorm() > 0.0 ? Vec2(d / d.norm()) : Vec2(1.0, 0.0);
  const double ma_u = a.moment.dot(u);
  const double mb_u = b.moment.dot(u);
  const double r2 = r * r;
  return strength / (r2 * r2) *
         (b.moment * ma_u + a.moment * mb_u + u * (a.moment.dot(b.moment) - 5.0 * ma_u * mb_u));
}

void add_magnet_forces(const std::array<Magnet, 4>& a, const Vec2& center_a,
                       const std::array<Magnet, 4>& b, const Vec2& center_b,
                       const MagnetParams& params, Wrench& wrench_a, Wrench& wrench_b) {
  // Rank the 16 pairs by distance; ties keep index order so the choice is deterministic.
  std::array<std::pair<double, int>, 16> pairs;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      const auto ij = static_cast<std::size_t>(4 * i + j);
      pairs[ij] = {(b[static_cast<std::size_t>(j)].position - a[static_cast<std::size_t>(i)].position).squaredNorm(),
                   4 * i + j};
    }
  }
  const auto k = static_cast<std::size_t>(std::clamp(params.nearest_pairs, 1, 16));
  if (k < pairs.size()) {
    std::partial_sort(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(k), pairs.end());
  }
  for (std::size_t n = 0; n < k; ++n) {
    const Magnet& ma = a[static_cast<std::size_t>(pairs[n].second / 4)];
    const Magnet& mb = b[static_cast<std::size_t>(pairs[n].second % 4)];
    const Vec2 f = dipole_force(ma, mb, params.strength, params.min_separation);
    wrench_b.force += f;
    wrench_b.torque += cross(mb.position - center_b, f);
    wrench_a.force -= f;
    wrench_a.torque -= cross(ma.position - center_a, f);
  }
}

}  // namespace mmc::sim
