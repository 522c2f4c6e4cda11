#include "tools/report/experiment_statistics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>
#include <tuple>

namespace mmc::tools {
namespace {

using planner::ExperimentRecord;

// Suites and strategies sort in the order of their enums; the record reader admits no others.
int suite_rank(const std::string& suite) { return static_cast<int>(planner::parse_suite(suite).value()); }
int strategy_rank(const std::string& strategy) { return static_cast<int>(planner::parse_strategy(strategy).value()); }

auto group_key(const ExperimentRecord& r) { return std::tuple(suite_rank(r.suite), r.point_index, strategy_rank(r.strategy)); }

// The base instance a reliability record was perturbed from: everything but the point.
auto base_key(const ExperimentRecord& r) {
  return std::tuple(r.sample, r.base_seed, r.allow_contacts, strategy_rank(r.strategy));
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
      g.suite = r.suite;
      g.point_index = r.point_index;
      g.point = r.point;
      g.strategy = r.strategy;
    }
    ++g.instances;
    g.planning_times.push_back(r.planning_time_s);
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
  const std::string suite(planner::to_string(planner::Suite::kReliability));
  std::map<decltype(base_key(records.front())), bool> base_success;
  for (const ExperimentRecord& r : records) {
    if (r.suite == suite && r.parameters.perturbation == 0.0) base_success.emplace(base_key(r), r.success);
  }
  std::map<std::tuple<int, int>, AgreementStatistics> groups;
  for (const ExperimentRecord& r : records) {
    if (r.suite != suite || r.parameters.perturbation == 0.0) continue;
    const auto base = base_success.find(base_key(r));
    if (base == base_success.end()) continue;
    AgreementStatistics& a = groups[std::tuple(r.point_index, strategy_rank(r.strategy))];
    a.point_index = r.point_index;
    a.point = r.point;
    a.strategy = r.strategy;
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
