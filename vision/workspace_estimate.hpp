#pragma once
// The workspace as the camera sees it: tracked cubes, the polyominoes they form, and the field
// azimuth read off their headings.
//
// Structures come from core/structures.hpp, run on the tracked poses, so the vision pipeline,
// the simulator and the planner agree on what a workspace holds. Every cube aligns its north
// face with the field, so the field azimuth is estimated as the circular mean of the cube
// headings, weighted by track quality.

#include <optional>
#include <vector>

#include "core/configuration.hpp"
#include "core/structures.hpp"
#include "vision/cube_tracker.hpp"

namespace mmc::vision {

struct WorkspaceEstimate {
  /// The tracked cubes only, by ascending cube index, with the estimated field azimuth
  /// (elevation neutral: a camera cannot see it).
  Configuration config;
  /// cube_ids[k]: the cube index (tag table row) of config.cubes[k].
  std::vector<int> cube_ids;
  /// Structures whose `cubes` hold cube indices (tag table rows), not positions in `config`.
  std::vector<Structure> structures;
  /// Whether any cube was tracked to estimate the azimuth from.
  bool azimuth_estimated = false;
};

/// The quality-weighted circular mean of the track headings, if there are tracks.
std::optional<double> estimate_field_azimuth(const std::vector<CubeTrack>& tracks);

/// `fallback_azimuth` is used when there is no track.
WorkspaceEstimate estimate_workspace(const std::vector<CubeTrack>& tracks, const Workspace& workspace,
                                     double cube_radius, const ConnectionTolerance& tolerance,
                                     double fallback_azimuth = 0.0);

}  // namespace mmc::vision
