#include "tools/report/experiment_statistics.hpp"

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

// The base instance a reliability record was perturbed from: everything but the point.
auto base_key(const ExperimentRecord& r) {
  return std::tuple(r.instance.sample, r.instance.base_seed, r.instance.allow_contacts, r.instance.strategy);
}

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
      g.plan_stacks.push_back(r.n_plan_stack);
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

std::vector<AgreementStatistics> reliability_agreement(const std::vector<ExperimentRecord>& records) {
  const auto perturbed = [](const ExperimentRecord& r) { return r.instance.point.parameters.perturbation > 0.0; };
  const auto reliability = [](const ExperimentRecord& r) { return r.instance.suite == planner::Suite::kReliability; };
  std::map<decltype(base_key(records.front())), bool> base_success;
  for (const ExperimentRecord& r : records) {
    if (reliability(r) && !perturbed(r)) base_success.emplace(base_key(r), r.success);
  }
  std::map<decltype(group_key(records.front())), AgreementStatistics> groups;
  for (const ExperimentRecord& r : records) {
    if (!reliability(r) || !perturbed(r)) continue;
    const auto base = base_success.find(base_key(r));
    if (base == base_success.end()) continue;
    AgreementStatistics& a = groups[group_key(r)];
    a.point = r.instance.point;
    a.strategy = r.instance.strategy;
    ++a.pairs;
    a.same_outcome += base->second == r.success;
    a.lost += base->second && !r.success;
    a.gained += !base->second && r.success;
  }
  std::vector<AgreementStatistics> result;
  for (auto& [key, a] : groups) result.push_back(a);
  return result;
}

}  // namespace mmc::tools
