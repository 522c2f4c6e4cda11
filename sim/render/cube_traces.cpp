#include "sim/render/cube_traces.hpp"
#include "core/file_format.hpp"

#include <stdexcept>

#include <nlohmann/json.hpp>

namespace mmc::sim {

void CubeTraces::append(const Configuration& config, double min_spacing) {
  if (config.cubes.size() < paths.size()) {
    throw std::invalid_argument("CubeTraces::append: the configuration has fewer cubes than traces");
  }
  paths.resize(config.cubes.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    const Vec2& p = config.cubes[i].pose.position;
    if (paths[i].empty() || (p - paths[i].back()).norm() >= min_spacing) paths[i].push_back(p);
  }
}

nlohmann::json to_json(const CubeTraces& traces) {
  nlohmann::json paths = nlohmann::json::array();
  for (const auto& path : traces.paths) {
    nlohmann::json points = nlohmann::json::array();
    for (const Vec2& p : path) points.push_back({p.x(), p.y()});
    paths.push_back(std::move(points));
  }
  return {{"traces", std::move(paths)}};
}

CubeTraces cube_traces_from_json(const JsonReader& in) {
  in.expect_keys({"traces"});
  CubeTraces traces;
  for (const JsonReader& path : in.at("traces").elements()) {
    auto& points = traces.paths.emplace_back();
    for (const JsonReader& point : path.elements()) {
      const std::vector<JsonReader> xy = point.elements();
      if (xy.size() != 2) point.fail("a point must be [x, y] in metres");
      points.emplace_back(xy[0].number(), xy[1].number());
    }
  }
  return traces;
}

CubeTraces read_cube_traces_file(const std::filesystem::path& path) {
  const nlohmann::json doc = read_json_document(path, {formats::kTraces});
  return cube_traces_from_json(JsonReader(doc, path.string()));
}

void write_cube_traces_file(const std::filesystem::path& path, const CubeTraces& traces) {
  write_json_document(path, formats::kTraces, to_json(traces));
}

}  // namespace mmc::sim
