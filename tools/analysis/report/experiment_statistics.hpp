#pragma once
// Statistics of experiment results per suite, parameter point and strategy: what the tables
// and plots of `mmc report` show.
//
// Shares are over all instances of a group. Planning time and the search effort (n_local,
// n_config) are over all instances too — a timed-out instance counts with the time it took,
// about its time limit, which is what a user waits. Cost and plan-stack size exist only for
// successful plans and are over the successes.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "planner/experiment_record.hpp"

namespace mmc::tools {

/// The q-quantile (0 ≤ q ≤ 1) of non-empty `values`, by linear interpolation between the order
/// statistics at position q·(n − 1) (Hyndman and Fan's type 7, NumPy's default): the median of
/// {1, 2, 3, 4} is 2.5, its 0.9-quantile 3.7.
double quantile(std::vector<double> values, double q);
double mean(const std::vector<double>& values);

struct GroupStatistics {
  planner::Suite suite = planner::Suite::kSize;
  planner::ParameterPoint point;
  planner::Strategy strategy = planner::Strategy::kMinDist;

  std::size_t instances = 0;
  std::size_t successes = 0;
  std::size_t timeouts = 0;
  std::size_t start_off_graph = 0;  // failed at once: the start's structures are not a TCSA node
  std::size_t other_failures = 0;
  std::map<std::string, std::size_t> failures;  // reason → count, timeouts and off-graph starts included

  std::vector<double> planning_times;  // s, every instance
  std::vector<double> planning_cpus;   // CPU s, every instance
  std::vector<double> costs;           // successes
  std::vector<double> steps;           // rotations plus cycles, successes whose records have them
  std::vector<double> n_local;         // every instance
  std::vector<double> n_config;        // every instance
  std::vector<double> plan_stacks;     // successes
  double time_limit = 0.0;             // the largest timeout_s of the group
  std::size_t replayed_exact = 0;      // successes whose replay ended where the plan says
  std::size_t replayed_assembled = 0;  // successes whose replay holds the target
  /// Open-loop replays from moved starts, by displacement (r_C): (replays, assembled).
  std::map<double, std::pair<std::size_t, std::size_t>> open_loop;

  double percent(std::size_t count) const { return 100.0 * static_cast<double>(count) / static_cast<double>(instances); }
};

/// One group per (suite, point, strategy) present, ordered by suite (in the order of
/// planner::Suite), point index and strategy (in the order of planner::Strategy).
std::vector<GroupStatistics> group_statistics(const std::vector<planner::ExperimentRecord>& records);

/// The Wilson score interval of a proportion of `successes` in `trials` at confidence z
/// (1.96: 95 %), as fractions; [0, 1] for no trials.
std::pair<double, double> wilson_interval(std::size_t successes, std::size_t trials, double z = 1.96);

}  // namespace mmc::tools
