#include "planner/connection_options.hpp"

#include <algorithm>

namespace mmc::planner {

std::string_view to_string(Strategy strategy) {
  switch (strategy) {
    case Strategy::kMinDist: return "min-dist";
    case Strategy::kGrowLargest: return "grow-largest";
    case Strategy::kGrowSmallest: return "grow-smallest";
  }
  return "?";
}

std::optional<Strategy> parse_strategy(std::string_view text) {
  if (text == "min-dist") return Strategy::kMinDist;
  if (text == "grow-largest") return Strategy::kGrowLargest;
  if (text == "grow-smallest") return Strategy::kGrowSmallest;
  return std::nullopt;
}

std::vector<ConnectionOption> connection_options(const TcsaGraph& graph, TcsaNodeId node,
                                                 const Configuration& config,
                                                 const std::vector<Structure>& structures, Strategy strategy) {
  std::vector<ConnectionOption> options;
  for (const TcsaEdge& edge : graph.assembly_edges(node)) {
    const TcsaJoin& join = graph.join(edge);
    if (join.face_pairs.empty()) continue;
    const FacePair& faces = join.face_pairs.front();  // north–south first
    for (const Structure& p : structures) {
      if (p.shape != join.part_p) continue;
      for (const Structure& q : structures) {
        if (&q == &p || q.shape != join.part_q) continue;
        ConnectionOption o;
        o.request = {p.cube_at(faces.first.cell), faces.first.face, q.cube_at(faces.second.cell), faces.second.face};
        o.edge = edge;
        o.distance = (config.cubes[static_cast<std::size_t>(o.request.cube_a)].pose.position -
                      config.cubes[static_cast<std::size_t>(o.request.cube_b)].pose.position)
                         .norm();
        o.joined_size = join.joined.size();
        options.push_back(o);
      }
    }
  }
  const auto by_distance = [](const ConnectionOption& a, const ConnectionOption& b) { return a.distance < b.distance; };
  switch (strategy) {
    case Strategy::kMinDist:
      std::stable_sort(options.begin(), options.end(), by_distance);
      break;
    case Strategy::kGrowLargest:
      std::stable_sort(options.begin(), options.end(), [&](const ConnectionOption& a, const ConnectionOption& b) {
        return a.joined_size != b.joined_size ? a.joined_size > b.joined_size : by_distance(a, b);
      });
      break;
    case Strategy::kGrowSmallest:
      std::stable_sort(options.begin(), options.end(), [&](const ConnectionOption& a, const ConnectionOption& b) {
        return a.joined_size != b.joined_size ? a.joined_size < b.joined_size : by_distance(a, b);
      });
      break;
  }
  return options;
}

}  // namespace mmc::planner
