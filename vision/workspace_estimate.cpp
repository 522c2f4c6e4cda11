#include "vision/workspace_estimate.hpp"

#include <cmath>

namespace mmc::vision {

std::optional<double> estimate_field_azimuth(const std::vector<CubeTrack>& tracks) {
  double sin_sum = 0.0;
  double cos_sum = 0.0;
  for (const CubeTrack& t : tracks) {
    sin_sum += t.quality * std::sin(t.pose.theta);
    cos_sum += t.quality * std::cos(t.pose.theta);
  }
  if (tracks.empty() || (sin_sum == 0.0 && cos_sum == 0.0)) return std::nullopt;
  return std::atan2(sin_sum, cos_sum);
}

WorkspaceEstimate estimate_workspace(const std::vector<CubeTrack>& tracks, const Workspace& workspace,
                                     double cube_radius, const ConnectionTolerance& tolerance,
                                     double fallback_azimuth) {
  WorkspaceEstimate out;
  const std::optional<double> azimuth = estimate_field_azimuth(tracks);
  out.azimuth_estimated = azimuth.has_value();
  out.config.workspace = workspace;
  out.config.cube_radius = cube_radius;
  out.config.field = {azimuth.value_or(fallback_azimuth), Elevation::kNeutral};
  for (const CubeTrack& t : tracks) {
    out.config.cubes.push_back({t.type, t.pose, t.velocity});
    out.cube_ids.push_back(t.cube);
  }
  out.structures = find_structures(out.config, tolerance);
  for (Structure& s : out.structures) {
    // Tracks are sorted by cube, so the mapping keeps `cubes` ascending.
    for (int& cube : s.cubes) cube = out.cube_ids[static_cast<std::size_t>(cube)];
  }
  return out;
}

}  // namespace mmc::vision
