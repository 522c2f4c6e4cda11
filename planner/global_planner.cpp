#include "planner/global_planner.hpp"

#include <algorithm>
#include <chrono>
#include <thread>

#include "core/structures.hpp"
#include "sim/simulator.hpp"
#include "planner/tcsa_graph.hpp"
#include "planner/thread_cpu_clock.hpp"

namespace mmc::planner {
namespace {

using Clock = std::chrono::steady_clock;

struct Frame {
  Configuration config;
  std::vector<ConnectionOption> options;
  std::size_t next = 0;
  int rejections_in_a_row = 0;
  std::optional<PlanStep> arrival;     // the local plan that led here (none for the start)
  std::map<std::size_t, LocalPlan> ready;  // plans of options after `next`, computed ahead
};

// Where the plan stands after a local plan: success, or a clean failure that still moved the
// workspace to another node of the graph, can be built on.
bool worth_keeping(const LocalPlan& plan, const TcsaGraph& graph, TcsaNodeId from, std::optional<TcsaNodeId> to) {
  if (!to) return false;
  if (plan.success()) return true;
  switch (plan.outcome) {
    case LocalOutcome::kImpossible:
    case LocalOutcome::kConnectedElsewhere:
    case LocalOutcome::kStuck:
    case LocalOutcome::kBudget: return *to != from && graph.part_count(*to) < graph.part_count(from);
    default: return false;
  }
}

std::string count_text(std::size_t red, std::size_t blue) {
  return std::to_string(red) + " red and " + std::to_string(blue) + " blue";
}

}  // namespace

GlobalPlan plan_global(const Configuration& start, const Polyomino& target, const GlobalPlannerOptions& options,
                       const sim::SimParams& sim_params) {
  const auto began = Clock::now();
  const auto deadline = began + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.timeout_s));
  GlobalPlan result;
  result.final_state = start;
  int simulated = 0;  // local plans run, including those planned ahead and never used
  const double cpu_start = thread_cpu_seconds();
  double other_threads_cpu = 0.0;  // look-ahead threads, and variants on threads of their own
  const auto done = [&](std::string failure) {
    result.n_local_ahead = simulated - result.n_local;
    result.planning_cpu_s = thread_cpu_seconds() - cpu_start + other_threads_cpu;
    result.success = failure.empty();
    result.failure = std::move(failure);
    result.planning_time_s = std::chrono::duration<double>(Clock::now() - began).count();
    return result;
  };

  std::size_t red = 0;
  for (const CubeState& c : start.cubes) red += c.type == CubeType::kRed;
  const std::size_t blue = start.cubes.size() - red;
  if (red != target.count(CubeType::kRed) || blue != target.count(CubeType::kBlue)) {
    return done("the workspace holds " + count_text(red, blue) + " cubes, the target needs " +
                count_text(target.count(CubeType::kRed), target.count(CubeType::kBlue)));
  }
  const TcsaGraph graph(target);
  result.tcsa_nodes = graph.node_count();
  result.tcsa_edges = graph.edge_count();
  const auto node_of = [&](const Configuration& c) {
    return graph.find(shapes_of(find_structures(c, sim_params.connection)));
  };
  if (!node_of(start)) return done("the initial structures are not a node of the assembly graph");
  // Let the joins the magnets make anyway happen first.
  Configuration settled = start;
  if (options.settle_s > 0.0) {
    sim::Simulator sim(start, sim_params);
    sim.advance(options.settle_s);
    if (sim.shapes() != shapes_of(find_structures(start, sim_params.connection))) {
      settled = sim.snapshot();
      result.settle.push_back(Wait{sim.time()});
    }
  }
  result.settled_state = settled;
  const auto start_node = node_of(settled);
  if (!start_node) {
    return done("cubes within magnet reach join into structures outside the assembly graph before any motion");
  }
  const MultisetFilter in_graph = [&](const PolyominoMultiset& m) { return graph.contains(m); };

  // Plans the next `jobs` options of a frame at once, one per thread. Their results are used in
  // option order, exactly as one after another, so threads change the speed, never the plan.
  const std::size_t jobs = std::max(1, options.jobs);
  LocalPlannerOptions local = options.local;
  if (jobs > 1) local.parallel = false;  // the cores are busy with options already
  const auto plan_ahead = [&](Frame& f) {
    const std::size_t end = std::min(f.options.size(), f.next + jobs);
    std::vector<std::size_t> todo;
    for (std::size_t k = f.next; k < end; ++k) {
      if (!f.ready.contains(k)) todo.push_back(k);
    }
    std::vector<LocalPlan> plans(todo.size());
    std::vector<double> thread_cpu(todo.size(), 0.0);
    const auto run = [&](std::size_t i) {
      plans[i] = plan_local(f.config, f.options[todo[i]].request, local, sim_params, in_graph, deadline);
    };
    std::vector<std::thread> threads;
    for (std::size_t i = 1; i < todo.size(); ++i) {
      threads.emplace_back([&, i] {
        const double cpu = thread_cpu_seconds();
        run(i);
        thread_cpu[i] = thread_cpu_seconds() - cpu;
      });
    }
    if (!todo.empty()) run(0);
    for (std::thread& t : threads) t.join();
    for (std::size_t i = 0; i < todo.size(); ++i) {
      if (plans[i].stats.sim_steps_total > 0) ++simulated;
      other_threads_cpu += thread_cpu[i] + plans[i].stats.helper_cpu_s;
      f.ready.emplace(todo[i], std::move(plans[i]));
    }
  };

  std::vector<Frame> stack;
  const auto push = [&](Configuration config, TcsaNodeId node, std::optional<PlanStep> arrival) {
    const auto structures = find_structures(config, sim_params.connection);
    std::vector<ConnectionOption> choices = connection_options(graph, node, config, structures, options.strategy);
    stack.push_back({std::move(config), std::move(choices), 0, 0, std::move(arrival), {}});
    ++result.n_config;
  };
  push(settled, *start_node, std::nullopt);
  while (!stack.empty()) {
    Frame& top = stack.back();
    const TcsaNodeId node = *node_of(top.config);
    if (node == graph.target_node()) {
      result.motions = result.settle;
      for (const Frame& f : stack) {
        if (!f.arrival) continue;
        result.steps.push_back(*f.arrival);
        result.motions.insert(result.motions.end(), f.arrival->plan.motions.begin(), f.arrival->plan.motions.end());
      }
      result.cost = total_cost(result.motions);
      result.final_state = top.config;
      return done("");
    }
    if (Clock::now() > deadline) return done("time limit");
    const bool dead_end = options.dead_end_rejections > 0 && stack.size() > 1 &&
                          top.rejections_in_a_row >= options.dead_end_rejections;
    if (top.next >= top.options.size() || dead_end) {
      stack.pop_back();
      continue;
    }
    if (!top.ready.contains(top.next)) plan_ahead(top);
    const ConnectionOption option = top.options[top.next];
    LocalPlan plan = std::move(top.ready.at(top.next));
    top.ready.erase(top.next++);
    if (plan.stats.sim_steps_total > 0) ++result.n_local;
    ++result.local_outcomes[plan.success() ? "success" : plan.failure_reason()];
    if (plan.outcome == LocalOutcome::kTimeout) return done("time limit");
    const auto reached = node_of(plan.final_state);
    const bool keep = worth_keeping(plan, graph, node, reached);
    const bool left_graph = plan.outcome == LocalOutcome::kRejected || plan.outcome == LocalOutcome::kInvalidPolyomino;
    top.rejections_in_a_row = left_graph ? top.rejections_in_a_row + 1 : 0;
    if (options.on_local_plan) {
      options.on_local_plan({stack.size() - 1, top.next - 1, top.options.size(), &option, &plan, keep});
    }
    if (!keep) continue;
    Configuration next = plan.final_state;
    push(std::move(next), *reached, PlanStep{option, std::move(plan)});
  }
  return done("no connection option left to try");
}

}  // namespace mmc::planner
