#pragma once
// The paths cubes have taken, for drawing traces in pictures and videos.
//
// paths[i] is cube i's centre over time (world frame, metres), oldest first; cube order is
// identity, as in every configuration. A traces file holds the same in JSON:
//
//   {"traces": [[[x, y], [x, y], ...], [...], ...]}    one array of points per cube
//
// It may list fewer paths than the configuration has cubes (the rest have no trace).

#include <filesystem>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/configuration.hpp"
#include "core/json_reader.hpp"

namespace mmc::sim {

struct CubeTraces {
  std::vector<std::vector<Vec2>> paths;

  /// Appends every cube's position to its path, except where the cube moved less than
  /// `min_spacing` (m) since the last kept point, so long runs stay small. Throws
  /// std::invalid_argument if `config` has fewer cubes than there are paths.
  void append(const Configuration& config, double min_spacing);

  bool operator==(const CubeTraces&) const = default;
};

nlohmann::json to_json(const CubeTraces& traces);
/// Reads {"traces": [...]}; errors name the source and the JSON path.
CubeTraces cube_traces_from_json(const JsonReader& in);
CubeTraces read_cube_traces_file(const std::filesystem::path& path);
void write_cube_traces_file(const std::filesystem::path& path, const CubeTraces& traces);

}  // namespace mmc::sim
