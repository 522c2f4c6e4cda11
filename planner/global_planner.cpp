#include "planner/global_planner.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

#include "core/structures.hpp"
#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"
#include "planner/fork_join.hpp"
#include "planner/tcsa_graph.hpp"
#include "planner/thread_cpu_clock.hpp"

namespace mmc::planner {
namespace {

using Clock = std::chrono::steady_clock;

constexpr const char* kNothingLeft = "no connection option left to try";
constexpr const char* kCancelled = "cancelled";
constexpr const char* kTimeLimit = "time limit";
constexpr const char* kNoneCheaper = "no plan cheaper than the one to beat";

// A local plan of an option, with what the search needs to decide on it.
struct Candidate {
  LocalPlan plan;
  std::optional<TcsaNodeId> reached;  // the graph node it ends in, if any
  bool keep = false;                  // worth keeping, and survives perturbation
  bool fragile = false;               // worth keeping, but does not survive perturbation
};

struct Frame {
  int id = 0;  // configurations pushed before it: names the frame whatever the threads
  Configuration config;
  double length = 0.0;  // of the plan from the start to here, under the local objective
  TcsaNodeId node;
  std::vector<ConnectionOption> options;
  std::size_t next = 0;
  int rejections_in_a_row = 0;
  std::optional<PlanStep> arrival;         // the local plan that led here (none for the start)
  std::map<std::size_t, Candidate> ready;  // options after `next`, planned ahead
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

// The target's graph within the planner's deadline and stop token, or nothing when one of them
// came first (`stopped` says which, and how far the build got).
std::optional<TcsaGraph> build_graph(const Polyomino& target, const TcsaBuildLimits& limits,
                                     std::optional<TcsaBuildStopped>& stopped) {
  try {
    return TcsaGraph(target, limits);
  } catch (const TcsaBuildStopped& e) {
    stopped = e;
    return std::nullopt;
  }
}

// The depth-first search of one plan_global call.
class GlobalSearch {
 public:
  GlobalSearch(const Polyomino& target, const GlobalPlannerOptions& options, const sim::SimParams& sim_params,
               double to_beat)
      : options_(options),
        sim_params_(sim_params),
        began_(Clock::now()),
        deadline_(began_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(options.timeout_s))),
        cpu_start_(thread_cpu_seconds()),
        graph_(build_graph(target, {kDefaultMaxTcsaEdges, deadline_, options.stop}, graph_stopped_)),
        in_graph_([this](const PolyominoMultiset& m) { return graph_->contains(m); }),
        jobs_(static_cast<std::size_t>(std::max(1, options.jobs))),
        local_(options.local),
        bound_(to_beat) {
    if (jobs_ > 1) local_.parallel = false;  // the cores are busy with options already
    result_.tcsa_nodes = graph_ ? graph_->node_count() : graph_stopped_->nodes();
    result_.tcsa_edges = graph_ ? graph_->edge_count() : graph_stopped_->edges();
  }

  GlobalPlan run(const Configuration& start) {
    result_.final_state = start;
    if (!graph_) return done(graph_stopped_->cancelled() ? kCancelled : kTimeLimit);
    if (!node_of(start)) {
      result_.start_in_graph = false;
      return off_graph(start, "the initial structures are not a node of the assembly graph");
    }
    // Let the joins the magnets make anyway happen first.
    Configuration settled = start;
    if (options_.settle_s > 0.0) {
      sim::Simulator sim(start, sim_params_);
      sim.advance(options_.settle_s);
      if (sim.shapes() != shapes_of(find_structures(start, sim_params_.connection))) {
        settled = sim.snapshot();
        result_.settle.push_back(Wait{sim.time()});
      }
    }
    result_.settled_state = settled;
    const auto start_node = node_of(settled);
    if (!start_node) {
      return off_graph(settled, "cubes within magnet reach join into structures outside the assembly graph before any motion");
    }
    push(settled, *start_node, 0.0, std::nullopt);
    while (!stack_.empty()) {
      Frame& top = stack_.back();
      if (top.node == graph_->target_node()) {
        keep_best();
        if (options_.effort.improve_local_plans <= 0) return finish_plan();
        stack_.pop_back();
        continue;
      }
      if (options_.stop.stop_requested()) return done(kCancelled);
      if (Clock::now() > deadline_) return finish_or(kTimeLimit);
      if (best_ && result_.n_local >= improve_until_) return finish_plan();
      const bool dead_end = options_.dead_end_rejections > 0 && stack_.size() > 1 &&
                            top.rejections_in_a_row >= options_.dead_end_rejections;
      if (top.next >= top.options.size() || dead_end) {
        stack_.pop_back();
        continue;
      }
      if (!top.ready.contains(top.next)) plan_ahead(top);
      const ConnectionOption option = top.options[top.next];
      Candidate c = std::move(top.ready.at(top.next));
      top.ready.erase(top.next++);
      if (c.plan.stats.sim_steps_total > 0) ++result_.n_local;
      ++result_.local_outcomes[c.fragile ? "fragile" : c.plan.success() ? "success" : c.plan.failure_reason()];
      if (c.plan.outcome == LocalOutcome::kTimeout) return finish_or(kTimeLimit);
      if (c.plan.outcome == LocalOutcome::kCancelled) return done(kCancelled);
      const bool left_graph =
          c.plan.outcome == LocalOutcome::kRejected || c.plan.outcome == LocalOutcome::kInvalidPolyomino;
      top.rejections_in_a_row = left_graph ? top.rejections_in_a_row + 1 : 0;
      if (options_.on_local_plan) {
        options_.on_local_plan({stack_.size() - 1, top.next - 1, top.options.size(), &option, &c.plan, c.keep});
      }
      if (!c.keep) continue;
      // Branch and bound: every join left costs more than nothing, so a branch already as long
      // as the plan to beat cannot end shorter.
      const double length = top.length + plan_length(c.plan.motions, options_.local.objective);
      if (length >= bound_) {
        ++result_.n_pruned;
        continue;
      }
      Configuration next = c.plan.final_state;
      push(std::move(next), *c.reached, length, PlanStep{option, std::move(c.plan)});
    }
    return finish_or(result_.n_pruned > 0 ? kNoneCheaper : kNothingLeft);
  }

 private:
  std::optional<TcsaNodeId> node_of(const Configuration& c) const {
    return graph_->find(shapes_of(find_structures(c, sim_params_.connection)));
  }

  void push(Configuration config, TcsaNodeId node, double length, std::optional<PlanStep> arrival) {
    const auto structures = find_structures(config, sim_params_.connection);
    std::vector<ConnectionOption> choices = connection_options(*graph_, node, config, structures, options_.strategy);
    stack_.push_back(
        {result_.n_config, std::move(config), length, node, std::move(choices), 0, 0, std::move(arrival), {}});
    ++result_.n_config;
  }

  // Plans the next `jobs` options of a frame at once, one per thread. Their results are used in
  // option order, exactly as one after another, so threads change the speed, never the plan.
  void plan_ahead(Frame& f) {
    const std::size_t end = std::min(f.options.size(), f.next + jobs_);
    std::vector<std::size_t> todo;
    for (std::size_t k = f.next; k < end; ++k) {
      if (!f.ready.contains(k)) todo.push_back(k);
    }
    std::vector<Candidate> candidates(todo.size());
    other_threads_cpu_ += fork_join(todo.size(), static_cast<int>(jobs_), [&](std::size_t i) {
      candidates[i] = evaluate(f, todo[i]);
    });
    for (std::size_t i = 0; i < todo.size(); ++i) {
      if (candidates[i].plan.stats.sim_steps_total > 0) ++simulated_;
      other_threads_cpu_ += candidates[i].plan.stats.helper_cpu_s;
      f.ready.emplace(todo[i], std::move(candidates[i]));
    }
  }

  // Plans option k of `f` and decides whether the search may build on it. Runs on any thread:
  // reads the frame and the graph only.
  Candidate evaluate(const Frame& f, std::size_t k) const {
    Candidate c;
    c.plan = plan_local(f.config, f.options[k].request, local_, sim_params_, in_graph_, {deadline_, options_.stop});
    c.reached = node_of(c.plan.final_state);
    if (!worth_keeping(c.plan, *graph_, f.node, c.reached)) return c;
    // Seeded by the frame and the option, so the check is the same whatever the threads.
    const std::uint64_t seed = (static_cast<std::uint64_t>(f.id) << 16) ^ k;
    c.keep = options_.robustness.replays <= 0 ||
             survives_perturbation(f.config, c.plan.motions, c.plan.final_state, options_.robustness, seed, sim_params_);
    c.fragile = !c.keep;
    return c;
  }

  // The stack, which holds the target, as the best plan when it is shorter than the one kept.
  void keep_best() {
    const Frame& top = stack_.back();
    ++result_.n_plans;
    if (top.length >= bound_) return;
    bound_ = top.length;
    if (!best_) improve_until_ = result_.n_local + options_.effort.improve_local_plans;
    best_.emplace();
    for (const Frame& f : stack_) {
      if (f.arrival) best_->push_back(*f.arrival);
    }
    result_.final_state = top.config;
  }

  GlobalPlan finish_plan() {
    result_.steps = std::move(*best_);
    result_.motions = result_.settle;
    for (const PlanStep& s : result_.steps) result_.motions.insert(result_.motions.end(), s.plan.motions.begin(), s.plan.motions.end());
    result_.cost = total_cost(result_.motions);
    return done("");
  }

  // The best plan found, if any, or the failure.
  GlobalPlan finish_or(std::string failure) { return best_ ? finish_plan() : done(std::move(failure)); }

  // Fails a plan whose start `c` is no node, saying which cubes must be pulled apart.
  GlobalPlan off_graph(const Configuration& c, std::string failure) {
    const std::vector<Structure> structures = find_structures(c, sim_params_.connection);
    std::vector<int>& cubes = result_.to_separate;
    const Structure* largest = nullptr;
    for (const Structure& st : structures) {
      if (!graph_->has_part(st.shape)) cubes.insert(cubes.end(), st.cubes.begin(), st.cubes.end());
      if (!largest || st.cubes.size() > largest->cubes.size()) largest = &st;
    }
    if (cubes.empty() && largest && largest->cubes.size() > 1) cubes = largest->cubes;
    std::sort(cubes.begin(), cubes.end());
    return done(std::move(failure));
  }

  GlobalPlan done(std::string failure) {
    result_.n_local_ahead = simulated_ - result_.n_local;
    result_.planning_cpu_s = thread_cpu_seconds() - cpu_start_ + other_threads_cpu_;
    result_.success = failure.empty();
    result_.timed_out = failure == kTimeLimit;
    result_.exhausted = failure == kNothingLeft;
    result_.failure = std::move(failure);
    result_.planning_time_s = std::chrono::duration<double>(Clock::now() - began_).count();
    return std::move(result_);
  }

  const GlobalPlannerOptions& options_;
  const sim::SimParams& sim_params_;
  const Clock::time_point began_;
  const Clock::time_point deadline_;
  const double cpu_start_;
  std::optional<TcsaBuildStopped> graph_stopped_;  // set before graph_ is, when its build stopped
  const std::optional<TcsaGraph> graph_;
  const MultisetFilter in_graph_;
  const std::size_t jobs_;
  LocalPlannerOptions local_;
  double bound_;  // the length a plan must be shorter than: the one to beat, then the best found
  GlobalPlan result_;
  std::vector<Frame> stack_;
  std::optional<std::vector<PlanStep>> best_;  // the steps of the best plan found
  int improve_until_ = 0;                      // local plans after which the search stops improving it
  int simulated_ = 0;              // local plans run, including those planned ahead and never used
  double other_threads_cpu_ = 0.0;  // look-ahead threads, and variants on threads of their own
};

// `plan`, with the work of an `earlier` run that came before it in the same call added.
GlobalPlan after(GlobalPlan plan, const GlobalPlan& earlier) {
  plan.planning_time_s += earlier.planning_time_s;
  plan.planning_cpu_s += earlier.planning_cpu_s;
  plan.n_local += earlier.n_local;
  plan.n_local_ahead += earlier.n_local_ahead;
  plan.n_config += earlier.n_config;
  plan.n_plans += earlier.n_plans;
  plan.n_pruned += earlier.n_pruned;
  for (const auto& [reason, count] : earlier.local_outcomes) plan.local_outcomes[reason] += count;
  return plan;
}

// The search, preferring plans whose local plans all survive perturbation.
// A plan must be shorter than `to_beat` under the local objective.
GlobalPlan plan_preferring_robust(const Configuration& start, const Polyomino& target,
                                  const GlobalPlannerOptions& options, const sim::SimParams& sim_params,
                                  double to_beat = std::numeric_limits<double>::infinity()) {
  GlobalPlan robust = GlobalSearch(target, options, sim_params, to_beat).run(start);
  if (robust.success || options.robustness.replays <= 0 || robust.failure != kNothingLeft) return robust;
  // Robustness is a preference: with no robust plan at all, the best the model allows, in
  // the time that is left.
  GlobalPlannerOptions trusting = options;
  trusting.robustness.replays = 0;
  trusting.timeout_s = std::max(0.0, options.timeout_s - robust.planning_time_s);
  GlobalPlan plan = GlobalSearch(target, trusting, sim_params, to_beat).run(start);
  plan.robust = false;
  return after(std::move(plan), robust);
}

// Whether `challenger` is a better plan than `incumbent`: a success, then a robust one, then
// shorter under `objective`; ties stay with the incumbent.
bool better(const GlobalPlan& challenger, const GlobalPlan& incumbent, LocalObjective objective) {
  if (challenger.success != incumbent.success) return challenger.success;
  if (!challenger.success) return false;
  if (challenger.robust != incumbent.robust) return challenger.robust;
  return plan_length(challenger.motions, objective) < plan_length(incumbent.motions, objective);
}

}  // namespace

GlobalPlan plan_global(const Configuration& start, const Polyomino& target, const GlobalPlannerOptions& options,
                       const sim::SimParams& sim_params) {
  std::size_t red = 0;
  for (const CubeState& c : start.cubes) red += c.type == CubeType::kRed;
  const std::size_t blue = start.cubes.size() - red;
  const auto refuse = [&](std::string why) {
    GlobalPlan refused;
    refused.final_state = start;
    refused.failure = std::move(why);
    return refused;
  };
  if (red != target.count(CubeType::kRed) || blue != target.count(CubeType::kBlue)) {
    return refuse("the workspace holds " + count_text(red, blue) + " cubes, the target needs " +
                  count_text(target.count(CubeType::kRed), target.count(CubeType::kBlue)));
  }
  // No joins make such a shape: its magnets push it apart.
  if (!target.is_valid()) return refuse("the target is not a valid polyomino (same-colour east-west neighbours repel)");
  if (options.local.planner != LocalPlannerKind::kSearch) return plan_preferring_robust(start, target, options, sim_params);
  // Align–Walk–Realign's whole plan first (see the header): at the cost objective, since at the
  // steps angles it is slower and fails more often, and in half the time, so that where it runs
  // long the search still has the rest.
  GlobalPlannerOptions awr = options;
  awr.local.planner = LocalPlannerKind::kAwr;
  awr.local.objective = LocalObjective::kCost;
  awr.timeout_s = 0.5 * options.timeout_s;
  GlobalPlan warm = plan_preferring_robust(start, target, awr, sim_params);
  if (warm.failure == kCancelled || warm.planning_time_s >= options.timeout_s) return warm;
  GlobalPlannerOptions search = options;
  search.timeout_s = options.timeout_s - warm.planning_time_s;
  // A robust warm plan bounds the search: branches as long as it are cut.
  const double to_beat = warm.success && warm.robust ? plan_length(warm.motions, options.local.objective)
                                                     : std::numeric_limits<double>::infinity();
  GlobalPlan plan = plan_preferring_robust(start, target, search, sim_params, to_beat);
  if (plan.failure == kCancelled) return after(std::move(plan), warm);
  return better(plan, warm, options.local.objective) ? after(std::move(plan), warm) : after(std::move(warm), plan);
}

}  // namespace mmc::planner
