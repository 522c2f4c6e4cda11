#include "tools/analysis/report/experiment_statistics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>
#include <tuple>

namespace mmc::tools {
namespace {

using planner::ExperimentRecord;

// Groups sort by suite, point and strategy, in the order of the enums and of the suite's points.
auto group_key(const ExperimentRecord& r) { return std::tuple(r.instance.suite, r.instance.point.index, r.instance.strategy); }

}  // namespace

double quantile(std::vector<double> values, double q) {
  assert(!values.empty() && q >= 0.0 && q <= 1.0);
  std::sort(values.begin(), values.end());
  const double position = q * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  return values[below] + (position - static_cast<double>(below)) * (values[above] - values[below]);
}

double mean(const std::vector<double>& values) {
  assert(!values.empty());
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

std::vector<GroupStatistics> group_statistics(const std::vector<ExperimentRecord>& records) {
  std::map<decltype(group_key(records.front())), GroupStatistics> groups;
  for (const ExperimentRecord& r : records) {
    GroupStatistics& g = groups[group_key(r)];
    if (g.instances == 0) {
      g.suite = r.instance.suite;
      g.point = r.instance.point;
      g.strategy = r.instance.strategy;
    }
    ++g.instances;
    g.planning_times.push_back(r.planning_time_s);
    g.planning_cpus.push_back(r.planning_cpu_s);
    g.n_local.push_back(r.n_local);
    g.n_config.push_back(r.n_config);
    g.time_limit = std::max(g.time_limit, r.timeout_s);
    if (r.success) {
      ++g.successes;
      g.costs.push_back(r.cost);
      if (r.steps) g.steps.push_back(r.steps->total());
      g.plan_stacks.push_back(r.n_plan_stack);
      g.replayed_exact += r.replay && r.replay->exact;
      g.replayed_assembled += r.replay && r.replay->assembled;
      for (const planner::OpenLoopReplays& o : r.open_loop) {
        auto& [replays, assembled] = g.open_loop[o.perturbation_rc];
        replays += static_cast<std::size_t>(o.replays);
        assembled += static_cast<std::size_t>(o.assembled);
      }
      continue;
    }
    ++g.failures[r.failure];
    if (r.timeout) {
      ++g.timeouts;
    } else if (!r.start_in_graph) {
      ++g.start_off_graph;
    } else {
      ++g.other_failures;
    }
  }
  std::vector<GroupStatistics> result;
  for (auto& [key, g] : groups) result.push_back(std::move(g));
  return result;
}

std::pair<double, double> wilson_interval(std::size_t successes, std::size_t trials, double z) {
  if (trials == 0) return {0.0, 1.0};
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace mmc::tools
