// The study's statistics: regressions that recover known effects, bootstrap intervals, and the
// written study of real records.

#include "tools/analysis/study/study.hpp"

#include <cmath>
#include <fstream>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "planner/experiment_suites.hpp"
#include "planner/portable_random.hpp"
#include "sim/sim_params.hpp"
#include "tests/support/file_text.hpp"
#include "tests/support/mmc_command.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/analysis/study/effect_plot.hpp"
#include "tools/analysis/study/regression.hpp"

namespace mmc::tools {
namespace {

using ::testing::HasSubstr;

// n draws of two standard-normal features and an intercept column.
Eigen::MatrixXd random_design(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Eigen::MatrixXd x(n, 3);
  for (int i = 0; i < n; ++i) x.row(i) << 1.0, planner::standard_normal(rng), planner::standard_normal(rng);
  return x;
}

TEST(StudyRegression, LogisticRegressionRecoversKnownCoefficients) {
  const Eigen::MatrixXd x = random_design(20000, 3);
  const Eigen::Vector3d truth(0.5, 1.5, -0.8);
  std::mt19937_64 rng(4);
  Eigen::VectorXd y(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const double p = 1.0 / (1.0 + std::exp(-x.row(i).dot(truth)));
    y(i) = planner::uniform_unit(rng) < p ? 1.0 : 0.0;
  }
  const RegressionFit fit = fit_logistic(x, y, 0.0);
  ASSERT_TRUE(fit.converged);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(fit.coefficients(k), truth(k), 4.0 * fit.standard_errors(k)) << k;
    EXPECT_GT(fit.standard_errors(k), 0.005);
    EXPECT_LT(fit.standard_errors(k), 0.05);
  }
  // A penalty pulls the features' coefficients toward zero, never the intercept's by itself.
  const RegressionFit ridged = fit_logistic(x, y, 2000.0);
  EXPECT_LT(std::abs(ridged.coefficients(1)), std::abs(fit.coefficients(1)));
  EXPECT_LT(std::abs(ridged.coefficients(2)), std::abs(fit.coefficients(2)));
}

TEST(StudyRegression, SeparableOutcomesStayFiniteWithAPenalty) {
  const Eigen::MatrixXd x = random_design(200, 5);
  Eigen::VectorXd y(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) y(i) = x(i, 1) > 0 ? 1.0 : 0.0;  // perfectly separated
  const RegressionFit fit = fit_logistic(x, y, 1.0);
  EXPECT_TRUE(fit.converged);
  EXPECT_TRUE(std::isfinite(fit.coefficients(1)));
  EXPECT_GT(fit.coefficients(1), 2.0);
}

TEST(StudyRegression, LeastSquaresRecoversAnExactLineAndItsNoise) {
  const Eigen::MatrixXd x = random_design(5000, 6);
  std::mt19937_64 rng(7);
  Eigen::VectorXd y(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) y(i) = 2.0 + 0.7 * x(i, 1) - 0.2 * x(i, 2) + 0.1 * planner::standard_normal(rng);
  const RegressionFit fit = fit_least_squares(x, y, 0.0);
  EXPECT_NEAR(fit.coefficients(0), 2.0, 0.01);
  EXPECT_NEAR(fit.coefficients(1), 0.7, 0.01);
  EXPECT_NEAR(fit.coefficients(2), -0.2, 0.01);
  EXPECT_NEAR(fit.standard_errors(1), 0.1 / std::sqrt(5000.0), 0.0005);  // σ/√n for a unit-variance feature
  EXPECT_GT(fit.r_squared, 0.97);
}

TEST(StudyBootstrap, TheMedianIntervalHoldsTheMedianAndIsReproducible) {
  std::vector<double> values;
  for (int i = 1; i <= 101; ++i) values.push_back(i);
  const Interval a = bootstrap_median_interval(values, 2000, 9);
  EXPECT_LT(a.low, 51.0);
  EXPECT_GT(a.high, 51.0);
  EXPECT_GT(a.low, 35.0);  // about ±1.96·1.25·σ/√n ≈ ±14 around 51
  EXPECT_LT(a.high, 67.0);
  const Interval b = bootstrap_median_interval(values, 2000, 9);
  EXPECT_EQ(a.low, b.low);
  EXPECT_EQ(a.high, b.high);
  const Interval one = bootstrap_median_interval({4.0}, 500, 1);
  EXPECT_EQ(one.low, 4.0);
  EXPECT_EQ(one.high, 4.0);
}

TEST(StudyEffectPlot, ClearEffectsAreDarkOthersGrey) {
  ModelSummary m;
  m.outcome = "success";
  m.observations = 40;
  const auto effect = [](std::string term, double coefficient, double standard_error) {
    Effect e;
    e.term = std::move(term);
    e.coefficient = coefficient;
    e.standard_error = standard_error;
    e.ratio = std::exp(coefficient);
    e.ratio_interval = {std::exp(coefficient - 1.96 * standard_error), std::exp(coefficient + 1.96 * standard_error)};
    return e;
  };
  m.effects = {effect("n (cubes)", -1.0, 0.2), effect("holes", 0.1, 0.3)};
  const std::string svg = effect_plot_svg(m, "odds ratio per standard deviation");
  EXPECT_THAT(svg, HasSubstr("Effects on success (40 instances)"));
  EXPECT_THAT(svg, HasSubstr("fill=\"#1f4e99\"><title>n (cubes)"));
  EXPECT_THAT(svg, HasSubstr("fill=\"#a0a0a0\"><title>holes"));
  EXPECT_THAT(svg, HasSubstr("odds ratio per standard deviation"));
}

// Records of real size-suite instances with made-up outcomes: small targets assemble, large ones
// fail, and planning time grows as e^(0.3·n).
std::vector<planner::ExperimentRecord> made_up_size_records() {
  planner::SuiteOptions options;
  options.samples = 4;
  std::vector<planner::ExperimentRecord> records;
  const sim::SimParams sim;
  for (const planner::Instance& instance : planner::suite_instances(planner::Suite::kSize, options)) {
    const int n = instance.point.parameters.cubes;
    planner::GlobalPlan plan;
    plan.success = n < 8 || (n == 8 && instance.sample % 2 == 0);
    plan.failure = plan.success ? "" : "no connection option left to try";
    plan.cost = plan.success ? 10.0 * n : 0.0;
    plan.planning_time_s = std::exp(0.3 * n);
    const planner::InstanceFeatures features =
        planner::instance_features(instance.target.shape, instance.start, sim.magnet.critical_distance, sim.connection);
    planner::ExperimentRecord r = planner::make_record(instance, 600.0, features, true, plan);
    if (plan.success) r.replay = planner::PlanTruth{true, true};
    records.push_back(r);
  }
  return records;
}

TEST(Study, PerParameterRowsAndModelsFromRecords) {
  const Study study = analyse_study(made_up_size_records(), {});
  EXPECT_EQ(study.records, 8u * 4u * 3u);
  ASSERT_EQ(study.parameters.size(), 8u + 3u);  // n=5 … n=12, then the three strategies
  EXPECT_EQ(study.parameters.front().value, "n=5");
  EXPECT_EQ(study.parameters.front().successes, 12u);
  EXPECT_NEAR(study.parameters.front().median_time_s, std::exp(1.5), 1e-9);
  EXPECT_EQ(study.parameters[7].successes, 0u);
  EXPECT_FALSE(study.parameters[7].median_cost.has_value());
  EXPECT_EQ(study.parameters.back().parameter, "strategy");
  ASSERT_TRUE(study.success.has_value());
  ASSERT_TRUE(study.time.has_value());
  EXPECT_GT(study.time->r_squared, 0.99);  // log time is linear in n, which is a term
  // The workspace does not vary in the size suite, nor the made-up plans' TCSA graphs.
  EXPECT_THAT(study.success->left_out, ::testing::Contains("workspace area (r_C²)"));
  EXPECT_THAT(study.success->left_out, ::testing::Contains("log TCSA nodes"));
  // Every cube starts alone, so the start's structures are n again.
  EXPECT_THAT(study.success->left_out, ::testing::Contains("start structures (as n (cubes))"));
  EXPECT_THAT(study.answer, HasSubstr("96 planned instances"));
  EXPECT_THAT(study.answer, HasSubstr("slower"));
}

TEST(Study, WritesTheTablesAndTheEffectPlots) {
  const testing::TempDir dir;
  const std::filesystem::path md = write_study(analyse_study(made_up_size_records(), {}), dir.path() / "study");
  const std::string text = testing::file_text(md);
  EXPECT_THAT(text, HasSubstr("| size | n=12 | 12 | 0.0 % |"));
  EXPECT_THAT(text, HasSubstr("| strategy | min-dist | 32 |"));
  EXPECT_THAT(text, HasSubstr("## Success: logistic regression"));
  EXPECT_THAT(text, HasSubstr("## Planning time: regression of its logarithm"));
  EXPECT_THAT(testing::file_text(dir.path() / "study" / "effects_success.svg"), HasSubstr("<svg"));
  EXPECT_THAT(testing::file_text(dir.path() / "study" / "effects_time.svg"), HasSubstr("Effects on log planning time"));
}

TEST(MmcStudy, WritesTheStudyOfAResultsFileAndNamesABadOne) {
  const testing::TempDir dir;
  const std::filesystem::path results = dir.path() / "size.jsonl";
  {
    std::ofstream out(results);
    for (const planner::ExperimentRecord& r : made_up_size_records()) out << planner::to_json(r).dump() << "\n";
  }
  const testing::ProcessResult ok =
      testing::run_mmc({"study", results.string(), "--out", (dir.path() / "study").string(), "--bootstrap", "200"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_THAT(ok.out, HasSubstr("96 results"));
  EXPECT_THAT(testing::file_text(dir.path() / "study" / "study.md"), HasSubstr("| size | n=5 | 12 | 100.0 % |"));
  const testing::ProcessResult missing = testing::run_mmc({"study", (dir.path() / "none.jsonl").string(), "--out", "x"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("none.jsonl"));
  const testing::ProcessResult bad = testing::run_mmc({"study", results.string(), "--out", "x", "--bootstrap", "5"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("--bootstrap"));
}

TEST(Study, NoRecordsIsAnError) { EXPECT_THROW(analyse_study({}, {}), UserError); }

}  // namespace
}  // namespace mmc::tools
