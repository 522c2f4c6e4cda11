#include "planner/exhaustive_search.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <queue>
#include <tuple>

#include "core/structures.hpp"
#include "planner/local_bound.hpp"
#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"

namespace mmc::planner {
namespace {

// Every cube's position and heading, rounded to the merge resolution.
std::vector<long> merge_key(const Configuration& c, const ExhaustiveSearchDef& def) {
  std::vector<long> key;
  for (const CubeState& cube : c.cubes) {
    key.push_back(std::lround(cube.pose.position.x() / c.cube_radius / def.merge_distance));
    key.push_back(std::lround(cube.pose.position.y() / c.cube_radius / def.merge_distance));
    key.push_back(std::lround(cube.pose.theta / def.merge_heading));
  }
  return key;
}

bool joined(const std::vector<Connection>& connections, const LocalRequest& r) {
  const Connection want = r.cube_a < r.cube_b ? Connection{r.cube_a, r.face_a, r.cube_b}
                                              : Connection{r.cube_b, r.face_b, r.cube_a};
  for (const Connection& c : connections) {
    if (c == want) return true;
  }
  return false;
}

// A state of the search: how it was reached, for the plan at the end.
struct Node {
  Configuration state;
  long parent = -1;
  std::size_t macro = 0;
  double spent = 0.0;
  bool joined = false;  // the faces asked for are joined here: a goal, not expanded
};

}  // namespace

std::vector<Motion> walk_and_turn_macros(const std::vector<double>& alphas, const std::vector<double>& turns) {
  std::vector<Motion> macros;
  for (const double a : alphas) {
    macros.push_back(PivotWalk{a, 1});
    macros.push_back(PivotWalk{-a, 1});
  }
  for (const double t : turns) {
    macros.push_back(Rotate{t});
    macros.push_back(Rotate{-t});
  }
  return macros;
}

ExhaustiveResult exhaustive_search(const Configuration& start, const LocalRequest& request,
                                   const ExhaustiveSearchDef& def, const sim::SimParams& sim_params) {
  ExhaustiveResult result;
  double alpha_max = 0.0;
  for (const Motion& m : def.macros) {
    if (const auto* walk = std::get_if<PivotWalk>(&m)) alpha_max = std::max(alpha_max, std::abs(walk->alpha));
  }
  // What the order adds to the measure spent: nothing, or the bound still to come.
  const auto to_come = [&](const Node& n) {
    if (!def.guided || n.joined) return 0.0;
    const LocalBound b = local_lower_bound(n.state, request, alpha_max, sim_params);
    return def.measure == LocalObjective::kCost ? b.cost : static_cast<double>(b.steps);
  };
  std::vector<Node> nodes{{start, -1, 0, 0.0, false}};
  using Entry = std::tuple<double, long>;  // order, node (push order breaks ties)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  open.emplace(to_come(nodes[0]), 0);
  std::map<std::vector<long>, double> expanded_at;  // merged state: least measure it was expanded with
  while (!open.empty()) {
    const auto [order, index] = open.top();
    const Node& node = nodes[static_cast<std::size_t>(index)];
    if (node.joined) {
      // First in the order: every other way to a join costs at least as much.
      result.optimum = result.proven_below = node.spent;
      for (long n = index; n > 0; n = nodes[static_cast<std::size_t>(n)].parent) {
        const Motion& macro = def.macros[nodes[static_cast<std::size_t>(n)].macro];
        result.motions.insert(result.motions.begin(), {macro, Wait{def.settle}});
      }
      return result;
    }
    if (result.expanded == def.max_expanded) {
      result.gave_up = true;
      result.proven_below = order;
      return result;
    }
    open.pop();
    const auto [at, fresh] = expanded_at.try_emplace(merge_key(node.state, def), node.spent);
    if (!fresh) {
      if (node.spent >= at->second) continue;
      at->second = node.spent;
    }
    ++result.expanded;
    const Node from = node;  // `nodes` grows below
    for (std::size_t k = 0; k < def.macros.size(); ++k) {
      const double spent = from.spent + plan_length({def.macros[k]}, def.measure);
      if (spent > def.cap) continue;
      sim::Simulator sim(from.state, sim_params);
      sim::execute(sim, {def.macros[k], Wait{def.settle}});
      nodes.push_back({sim.snapshot(), index, k, spent, joined(sim.connections(), request)});
      open.emplace(spent + to_come(nodes.back()), static_cast<long>(nodes.size()) - 1);
    }
  }
  result.proven_below = def.cap;
  return result;
}

}  // namespace mmc::planner
