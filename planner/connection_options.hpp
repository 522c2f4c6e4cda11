#pragma once
// What can be joined next in a workspace, and in which order to try it (docs/architecture.md,
// "Global planner").
//
// For each assembly edge of the workspace's node in the TCSA graph — "join part P and part Q
// along this cut" — every pair of distinct physical structures shaped P and Q is an option,
// with one face pair of the cut (north–south preferred, as the graph lists them first).

#include <optional>
#include <string_view>
#include <vector>

#include "core/configuration.hpp"
#include "core/structures.hpp"
#include "planner/local_planner.hpp"
#include "planner/tcsa_graph.hpp"

namespace mmc::planner {

enum class Strategy {
  kMinDist,       // closest connection cubes first
  kGrowLargest,   // joins that make the largest structure first, then closest
  kGrowSmallest,  // joins that make the smallest structure first, then closest
};
std::string_view to_string(Strategy strategy);  // "min-dist", "grow-largest", "grow-smallest"
std::optional<Strategy> parse_strategy(std::string_view text);

struct ConnectionOption {
  LocalRequest request;       // cube_a in the structure shaped like part P, cube_b in part Q's
  TcsaEdge edge;              // the assembly edge this option follows
  double distance = 0.0;      // between the two connection cubes, m
  std::size_t joined_size = 0;  // cubes in the structure the join makes
};

/// Every option at `node`, for the physical `structures` of `config`, sorted by `strategy`
/// (ties keep the enumeration order: edges in graph order, structures in index order).
std::vector<ConnectionOption> connection_options(const TcsaGraph& graph, TcsaNodeId node,
                                                 const Configuration& config,
                                                 const std::vector<Structure>& structures, Strategy strategy);

}  // namespace mmc::planner
