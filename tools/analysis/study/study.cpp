#include "tools/analysis/study/study.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <random>
#include <tuple>

#include <fmt/format.h>

#include "core/error.hpp"
#include "planner/portable_random.hpp"
#include "tools/analysis/report/experiment_statistics.hpp"
#include "tools/analysis/study/effect_plot.hpp"
#include "tools/analysis/study/regression.hpp"

namespace mmc::tools {
namespace {

using planner::ExperimentRecord;

constexpr double kZ95 = 1.96;

// A model term: its name and its value for a record, in the feature's own units.
struct Term {
  std::string name;
  std::function<double(const ExperimentRecord&)> value;
};

std::vector<Term> model_terms() {
  using R = const ExperimentRecord&;
  std::vector<Term> terms = {
      {"n (cubes)", [](R r) { return double(r.features.cubes); }},
      {"red fraction", [](R r) { return r.features.red_fraction; }},
      {"workspace area (r_C²)", [](R r) { return r.features.workspace_area_rc2; }},
      {"workspace aspect", [](R r) { return r.features.workspace_aspect; }},
      {"target box (cells)", [](R r) { return double(r.features.target_width * r.features.target_height); }},
      {"target perimeter (edges)", [](R r) { return double(r.features.target_perimeter); }},
      {"monotone two-cuts", [](R r) { return double(r.features.two_cuts); }},
      {"caves", [](R r) { return double(r.features.caves); }},
      {"holes", [](R r) { return double(r.features.holes); }},
      {"log TCSA nodes", [](R r) { return std::log(std::max<double>(1.0, double(r.tcsa_nodes))); }},
      {"nearest pair (r_C)", [](R r) { return r.features.nearest_pair_rc; }},
      {"pairs within critical distance", [](R r) { return double(r.features.pairs_within_critical); }},
      {"start structures", [](R r) { return double(r.features.start_structures); }},
      {"nearest wall (r_C)", [](R r) { return r.features.nearest_wall_rc; }},
      {"mean wall distance (r_C)", [](R r) { return r.features.mean_wall_rc; }},
  };
  for (const planner::Strategy s : {planner::Strategy::kGrowLargest, planner::Strategy::kGrowSmallest}) {
    terms.push_back({"strategy " + std::string(to_string(s)), [s](R r) { return r.instance.strategy == s ? 1.0 : 0.0; }});
  }
  return terms;
}

ParameterSummary summarise(std::string parameter, std::string value, const std::vector<const ExperimentRecord*>& group,
                           const StudyOptions& options) {
  ParameterSummary s;
  s.parameter = std::move(parameter);
  s.value = std::move(value);
  std::vector<double> times;
  std::vector<double> costs;
  for (const ExperimentRecord* r : group) {
    ++s.instances;
    times.push_back(r->planning_time_s);
    if (r->success) {
      ++s.successes;
      costs.push_back(r->cost);
    }
  }
  const auto [low, high] = wilson_interval(s.successes, s.instances);
  s.success = {low, high};
  const std::uint64_t seed = planner::derive_seed(options.seed, s.parameter + "/" + s.value);
  s.median_time_s = quantile(times, 0.5);
  s.time_s = bootstrap_median_interval(times, options.bootstrap_replicates, planner::derive_seed(seed, "time"));
  if (!costs.empty()) {
    s.median_cost = quantile(costs, 0.5);
    s.cost = bootstrap_median_interval(costs, options.bootstrap_replicates, planner::derive_seed(seed, "cost"));
  }
  return s;
}

// The standardised design matrix of `terms` (with an intercept column), leaving out terms that
// do not vary or repeat an earlier term; `kept` gets the terms used and their standard deviations.
Eigen::MatrixXd design(const std::vector<ExperimentRecord>& records, const std::vector<Term>& terms,
                       std::vector<std::pair<std::string, double>>& kept, std::vector<std::string>& left_out) {
  const auto n = static_cast<Eigen::Index>(records.size());
  std::vector<Eigen::VectorXd> columns;
  for (const Term& term : terms) {
    Eigen::VectorXd v(n);
    for (Eigen::Index i = 0; i < n; ++i) v(i) = term.value(records[static_cast<std::size_t>(i)]);
    const double mean = v.mean();
    const double sd = std::sqrt((v.array() - mean).square().sum() / std::max<double>(1.0, double(n - 1)));
    if (!(sd > 1e-12 * std::max(1.0, std::abs(mean)))) {
      left_out.push_back(term.name);
      continue;
    }
    const Eigen::VectorXd z = (v.array() - mean) / sd;
    const auto same = std::find_if(columns.begin(), columns.end(), [&](const Eigen::VectorXd& c) {
      return (c - z).lpNorm<Eigen::Infinity>() < 1e-9 || (c + z).lpNorm<Eigen::Infinity>() < 1e-9;
    });
    if (same != columns.end()) {
      left_out.push_back(term.name + " (as " + kept[static_cast<std::size_t>(same - columns.begin())].first + ")");
      continue;
    }
    columns.push_back(z);
    kept.emplace_back(term.name, sd);
  }
  Eigen::MatrixXd x(n, static_cast<Eigen::Index>(columns.size()) + 1);
  x.col(0).setOnes();
  for (std::size_t k = 0; k < columns.size(); ++k) x.col(static_cast<Eigen::Index>(k) + 1) = columns[k];
  return x;
}

ModelSummary summarise_fit(std::string outcome, const RegressionFit& fit, const std::vector<std::pair<std::string, double>>& kept,
                           std::vector<std::string> left_out) {
  ModelSummary m;
  m.outcome = std::move(outcome);
  m.left_out = std::move(left_out);
  m.observations = fit.observations;
  m.converged = fit.converged;
  m.r_squared = fit.r_squared;
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const auto j = static_cast<Eigen::Index>(k) + 1;
    Effect e;
    e.term = kept[k].first;
    e.sd = kept[k].second;
    e.coefficient = fit.coefficients(j);
    e.standard_error = fit.standard_errors(j);
    e.ratio = std::exp(e.coefficient);
    e.ratio_interval = {std::exp(e.coefficient - kZ95 * e.standard_error), std::exp(e.coefficient + kZ95 * e.standard_error)};
    m.effects.push_back(e);
  }
  std::stable_sort(m.effects.begin(), m.effects.end(),
                   [](const Effect& a, const Effect& b) { return std::abs(a.coefficient) > std::abs(b.coefficient); });
  return m;
}

// "depends most on A (...), B (...) and C (...)", or that no effect is clear.
std::string describe_effects(const ModelSummary& model, const std::string& ratio_name, const std::string& up,
                             const std::string& down) {
  std::vector<std::string> clear;
  for (const Effect& e : model.effects) {
    if (!e.clear() || clear.size() == 3) continue;
    clear.push_back(fmt::format("{} ({} {:.2f} per standard deviation of {:.3g}, 95 % interval {:.2f}–{:.2f}: {})", e.term,
                                ratio_name, e.ratio, e.sd, e.ratio_interval.low, e.ratio_interval.high,
                                e.ratio > 1.0 ? up : down));
  }
  if (clear.empty()) return "shows no effect of any feature that is clear of chance at 95 %";
  std::string text = "depends most on ";
  for (std::size_t k = 0; k < clear.size(); ++k) text += (k == 0 ? "" : k + 1 == clear.size() ? " and " : ", ") + clear[k];
  return text;
}

}  // namespace

Interval bootstrap_median_interval(const std::vector<double>& values, int replicates, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<double> medians;
  std::vector<double> resample(values.size());
  for (int k = 0; k < replicates; ++k) {
    for (double& v : resample) v = values[planner::uniform_index(rng, values.size())];
    medians.push_back(quantile(resample, 0.5));
  }
  if (medians.empty()) return {quantile(values, 0.5), quantile(values, 0.5)};
  return {quantile(medians, 0.025), quantile(medians, 0.975)};
}

Study analyse_study(const std::vector<ExperimentRecord>& records, const StudyOptions& options) {
  if (records.empty()) throw UserError("the study has no results to analyse");
  Study study;
  study.records = records.size();
  std::map<std::tuple<planner::Suite, int>, std::vector<const ExperimentRecord*>> by_point;
  std::map<planner::Strategy, std::vector<const ExperimentRecord*>> by_strategy;
  for (const ExperimentRecord& r : records) {
    by_point[{r.instance.suite, r.instance.point.index}].push_back(&r);
    by_strategy[r.instance.strategy].push_back(&r);
  }
  for (const auto& [key, group] : by_point) {
    study.parameters.push_back(summarise(std::string(to_string(std::get<0>(key))), group.front()->instance.point.label, group, options));
  }
  for (const auto& [strategy, group] : by_strategy) {
    study.parameters.push_back(summarise("strategy", std::string(to_string(strategy)), group, options));
  }

  const std::vector<Term> terms = model_terms();
  std::vector<std::pair<std::string, double>> kept;
  std::vector<std::string> left_out;
  const Eigen::MatrixXd x = design(records, terms, kept, left_out);
  Eigen::VectorXd success(x.rows());
  Eigen::VectorXd log_time(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const ExperimentRecord& r = records[static_cast<std::size_t>(i)];
    success(i) = r.success ? 1.0 : 0.0;
    log_time(i) = std::log(std::max(r.planning_time_s, 1e-3));
  }
  const double rate = success.mean();
  if (rate > 0.0 && rate < 1.0) {
    study.success = summarise_fit("success", fit_logistic(x, success, options.ridge), kept, left_out);
  }
  if (x.rows() > x.cols()) {
    study.time = summarise_fit("log planning time", fit_least_squares(x, log_time, options.ridge), kept, left_out);
  }

  study.answer = fmt::format("Over {} planned instances ({:.1f} % assembled), ", records.size(), 100.0 * rate);
  study.answer += study.success ? "success " +
                                      describe_effects(*study.success, "odds ratio", "more often assembled", "less often assembled")
                                : "every instance had the same outcome, so no feature can be said to change it";
  study.answer += study.time ? "; planning time " +
                                   describe_effects(*study.time, "time factor", "slower", "faster") + "."
                             : "; too few instances to model planning time.";
  return study;
}

std::filesystem::path write_study(const Study& study, const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw UserError(dir.string() + ": cannot create the study folder: " + error.message());
  const std::filesystem::path md = dir / "study.md";
  std::ofstream out(md);
  if (!out) throw UserError("cannot write " + md.string());
  out << "# Which parameters make assembly hard\n\n"
      << "Written by `mmc study` from " << study.records << " results. " << study.answer << "\n\n"
      << "## Per parameter\n\n"
      << "Success with Wilson 95 % intervals; medians of planning time (every instance) and of plan cost "
      << "(successes) with percentile-bootstrap 95 % intervals.\n\n"
      << "| parameter | value | instances | success | 95 % interval | median time (s) | 95 % interval | median cost (rad) | 95 % interval |\n"
      << "|---|---|---|---|---|---|---|---|---|\n";
  for (const ParameterSummary& p : study.parameters) {
    out << fmt::format("| {} | {} | {} | {:.1f} % | {:.1f}–{:.1f} % | {:.3g} | {:.3g}–{:.3g} | ", p.parameter, p.value, p.instances,
                       100.0 * double(p.successes) / double(p.instances), 100.0 * p.success.low, 100.0 * p.success.high,
                       p.median_time_s, p.time_s.low, p.time_s.high);
    out << (p.median_cost ? fmt::format("{:.1f} | {:.1f}–{:.1f} |\n", *p.median_cost, p.cost->low, p.cost->high) : "– | – |\n");
  }
  for (const auto& [model, file, ratio] : {std::tuple{&study.success, "effects_success.svg", "odds ratio"},
                                           std::tuple{&study.time, "effects_time.svg", "time factor"}}) {
    if (!*model) continue;
    const ModelSummary& m = **model;
    out << "\n## " << (m.outcome == "success" ? "Success: logistic regression" : "Planning time: regression of its logarithm")
        << "\n\n"
        << fmt::format("{} instances; features standardised, ridge-penalised; ranked by effect size.", m.observations);
    if (m.outcome == "success" && !m.converged) out << " **The fit did not converge.**";
    if (m.outcome != "success") out << fmt::format(" R² = {:.3f}.", m.r_squared);
    if (!m.left_out.empty()) {
      out << " Left out, as they did not vary or repeat another term:";
      for (const std::string& t : m.left_out) out << " " << t << (&t == &m.left_out.back() ? "." : ",");
    }
    out << "\n\n![" << m.outcome << "](" << file << ")\n\n"
        << "| rank | term | per SD of | coefficient | std. error | " << ratio << " | 95 % interval | clear |\n"
        << "|---|---|---|---|---|---|---|---|\n";
    for (std::size_t k = 0; k < m.effects.size(); ++k) {
      const Effect& e = m.effects[k];
      out << fmt::format("| {} | {} | {:.3g} | {:+.3f} | {:.3f} | {:.2f} | {:.2f}–{:.2f} | {} |\n", k + 1, e.term, e.sd,
                         e.coefficient, e.standard_error, e.ratio, e.ratio_interval.low, e.ratio_interval.high,
                         e.clear() ? "yes" : "no");
    }
    write_effect_plot(m, std::string(ratio) + " per standard deviation (log scale)", dir / file);
  }
  if (!out) throw UserError("cannot write " + md.string());
  return md;
}

}  // namespace mmc::tools
