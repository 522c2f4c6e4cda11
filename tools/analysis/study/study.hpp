#pragma once
// `mmc study`: which parameters make assembly hard, from experiment results (docs/study.md).
//
// Two views of the same records. Per parameter: for every suite's parameter points, and for the
// strategies over all suites, the success rate with its Wilson 95 % interval and the medians
// of planning time (all instances) and plan cost (successes) with percentile-bootstrap 95 %
// intervals. Multivariate: a logistic regression of success and a least-squares regression of
// log planning time on the instance features (planner/instance_features.hpp) and the strategy,
// all standardised, so that each effect is per standard deviation of its feature: an odds ratio
// for success, a time factor for planning time (tools/analysis/study/regression.hpp). Effects
// are ranked by the size of their coefficient, and the answer names the largest whose interval
// excludes "no effect".

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "planner/experiment_record.hpp"

namespace mmc::tools {

struct StudyOptions {
  int bootstrap_replicates = 2000;
  std::uint64_t seed = 1;  // of the bootstrap; each interval draws from a seed of its own label
  double ridge = 1.0;      // penalty of both fits, on standardised features
};

struct Interval {
  double low = 0.0;
  double high = 0.0;
};

/// The records of one parameter value.
struct ParameterSummary {
  std::string parameter;  // the suite ("size") or "strategy"
  std::string value;      // the point ("n=8") or the strategy ("min-dist")
  std::size_t instances = 0;
  std::size_t successes = 0;
  Interval success;  // Wilson, as fractions
  double median_time_s = 0.0;
  Interval time_s;
  std::optional<double> median_cost;  // rad, successes only
  std::optional<Interval> cost;
};

/// One term of a fitted model.
struct Effect {
  std::string term;          // "n", "strategy grow-largest", ...
  double sd = 0.0;           // the feature's standard deviation, in its own units
  double coefficient = 0.0;  // per standard deviation
  double standard_error = 0.0;
  double ratio = 1.0;        // exp(coefficient): odds ratio or time factor per standard deviation
  Interval ratio_interval;   // exp(coefficient ± 1.96·standard_error)
  bool clear() const { return ratio_interval.low > 1.0 || ratio_interval.high < 1.0; }
};

struct ModelSummary {
  std::string outcome;          // "success", "log planning time"
  std::vector<Effect> effects;  // largest |coefficient| first
  /// Terms not fitted: those that did not vary, and those that repeat an earlier one
  /// exactly ("start structures (as n (cubes))" when every cube starts alone).
  std::vector<std::string> left_out;
  std::size_t observations = 0;
  bool converged = true;
  double r_squared = 0.0;  // the time model's
};

struct Study {
  std::vector<ParameterSummary> parameters;  // suites in order, their points in order, then strategies
  std::optional<ModelSummary> success;       // none when every instance succeeded or every one failed
  std::optional<ModelSummary> time;          // none with fewer instances than terms
  std::string answer;                        // plain language: what matters most, and how much
  std::size_t records = 0;
};

/// Analyses `records` (throws UserError when there are none).
Study analyse_study(const std::vector<planner::ExperimentRecord>& records, const StudyOptions& options);

/// The median's percentile-bootstrap interval of non-empty `values` at 95 %, from
/// `replicates` resamples drawn with `seed`.
Interval bootstrap_median_interval(const std::vector<double>& values, int replicates, std::uint64_t seed);

/// Writes DIR/study.md and the effect plots DIR/effects_success.svg and DIR/effects_time.svg;
/// returns the path of study.md.
std::filesystem::path write_study(const Study& study, const std::filesystem::path& dir);

}  // namespace mmc::tools
