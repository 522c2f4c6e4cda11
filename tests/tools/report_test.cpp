// `mmc report` (tools/analysis/report/, tools/app/mmc/report_command.cpp): statistics from hand-made
// results, the tables built from them, the charts, and bad input.

#include <filesystem>
#include <fstream>
#include <regex>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "planner/experiment_record.hpp"
#include "tests/support/mmc_command.hpp"
#include "tests/support/file_text.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/user_error.hpp"
#include "tools/analysis/hil/hil_record.hpp"
#include "tools/analysis/report/charts.hpp"
#include "tools/analysis/report/experiment_report.hpp"
#include "tools/analysis/report/experiment_statistics.hpp"

namespace mmc::tools {
namespace {

using ::testing::HasSubstr;
using planner::ExperimentRecord;

constexpr const char* kNoOptions = "no connection option left to try";
constexpr const char* kOffGraph = "the initial structures are not a node of the assembly graph";

planner::GlobalPlan succeeded(double time, double cost, int n_local, int n_config, int stack) {
  planner::GlobalPlan plan;
  plan.success = true;
  plan.planning_time_s = time;
  plan.planning_cpu_s = 0.5 * time;  // as if the machine had been busy
  plan.cost = cost;
  // Cycles of 2α = 1 rad: as many steps as the cost in rad.
  if (cost > 0.0) plan.motions = {PivotWalk{0.5, static_cast<int>(cost)}};
  plan.n_local = n_local;
  plan.n_config = n_config;
  plan.steps.resize(static_cast<std::size_t>(stack));
  return plan;
}

planner::GlobalPlan failed(double time, int n_local, int n_config, const char* reason) {
  planner::GlobalPlan plan = succeeded(time, 0.0, n_local, n_config, 0);
  plan.success = false;
  plan.failure = reason;
  return plan;
}

// A record of `suite` at point `point_index` planned into `plan` with a time limit of 4 s; its
// instance is a real one, so that the line reads back like any other.
ExperimentRecord record(planner::Suite suite, int point_index, int sample, planner::Strategy strategy,
                        const planner::GlobalPlan& plan, bool start_in_graph = true) {
  planner::SuiteOptions options;
  options.strategies = {strategy};
  const planner::ParameterPoint point = planner::suite_points(suite)[static_cast<std::size_t>(point_index)];
  const planner::Instance instance = planner::point_instances(suite, point, sample, options).front();
  const planner::InstanceFeatures features = planner::instance_features(instance.target.shape, instance.start, 5.0, {});
  ExperimentRecord r = planner::make_record(instance, 4.0, features, start_in_graph, plan);
  if (plan.success) r.replay = planner::PlanTruth{true, true};
  return r;
}

ExperimentRecord with_open_loop(ExperimentRecord r, std::vector<planner::OpenLoopReplays> open_loop) {
  r.open_loop = std::move(open_loop);
  return r;
}

constexpr auto kMinDist = planner::Strategy::kMinDist;
constexpr auto kGrowLargest = planner::Strategy::kGrowLargest;
constexpr auto kSize = planner::Suite::kSize;
constexpr auto kReliability = planner::Suite::kReliability;

// Size suite, n=5 (point 0) and n=6 (point 1); every figure below is worked out by hand.
std::vector<ExperimentRecord> size_records() {
  return {
      record(kSize, 0, 0, kMinDist, succeeded(1.0, 10.0, 2, 1, 4)),
      record(kSize, 0, 1, kMinDist, succeeded(2.0, 20.0, 4, 2, 4)),
      record(kSize, 0, 2, kMinDist, succeeded(3.0, 30.0, 6, 3, 5)),
      record(kSize, 0, 3, kMinDist, failed(4.0, 8, 4, "time limit")),  // at the time limit
      record(kSize, 0, 0, kGrowLargest, succeeded(0.5, 7.0, 3, 2, 4)),
      record(kSize, 0, 1, kGrowLargest, failed(1.5, 5, 2, kNoOptions)),
      record(kSize, 1, 0, kMinDist, failed(0.001, 0, 0, kOffGraph), false),
  };
}

// Reliability, n=8 (point 0): two successes replayed open-loop 10 times at 0.05 and 0.2 r_C
// (9 + 10 and 5 + 3 assembled), one failure; n=10 (point 1): one success whose replay from its
// start was not exact.
std::vector<ExperimentRecord> reliability_records() {
  ExperimentRecord inexact = record(kReliability, 1, 0, kMinDist, succeeded(1.0, 5.0, 1, 1, 9));
  inexact.replay = planner::PlanTruth{false, true};
  return {
      with_open_loop(record(kReliability, 0, 0, kMinDist, succeeded(1.0, 5.0, 1, 1, 7)), {{0.05, 10, 9}, {0.2, 10, 5}}),
      with_open_loop(record(kReliability, 0, 1, kMinDist, succeeded(1.0, 5.0, 1, 1, 7)), {{0.05, 10, 10}, {0.2, 10, 3}}),
      record(kReliability, 0, 2, kMinDist, failed(1.0, 1, 1, kNoOptions)),
      inexact,
  };
}

void write_lines(const std::filesystem::path& path, const std::vector<ExperimentRecord>& records) {
  std::ofstream out(path);
  for (const ExperimentRecord& r : records) out << planner::to_json(r).dump() << "\n";
}

TEST(ReportStatistics, QuantilesInterpolateBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.9), 3.7);
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(quantile({7}, 0.9), 7.0);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 100}, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(mean({1, 2, 3, 4, 100}), 22.0);
}

TEST(ReportStatistics, GroupsCountOutcomesApart) {
  const std::vector<ExperimentRecord> records = size_records();
  EXPECT_TRUE(records[3].timeout);  // failed when its 4 s were up
  EXPECT_FALSE(records[5].timeout);
  const std::vector<GroupStatistics> groups = group_statistics(records);
  ASSERT_EQ(groups.size(), 3u);
  const GroupStatistics& a = groups[0];
  EXPECT_EQ(a.point.label, "n=5");
  EXPECT_EQ(a.strategy, kMinDist);
  EXPECT_EQ(a.instances, 4u);
  EXPECT_EQ(a.successes, 3u);
  EXPECT_EQ(a.timeouts, 1u);
  EXPECT_EQ(a.other_failures, 0u);
  EXPECT_THAT(a.costs, ::testing::ElementsAre(10.0, 20.0, 30.0));
  EXPECT_THAT(a.plan_stacks, ::testing::ElementsAre(4.0, 4.0, 5.0));
  EXPECT_EQ(a.planning_times.size(), 4u);
  EXPECT_EQ(a.time_limit, 4.0);
  EXPECT_EQ(a.failures.at("time limit"), 1u);
  EXPECT_EQ(groups[1].strategy, kGrowLargest);
  EXPECT_EQ(groups[1].other_failures, 1u);
  EXPECT_EQ(groups[2].point.label, "n=6");
  EXPECT_EQ(groups[2].start_off_graph, 1u);
  EXPECT_EQ(groups[2].other_failures, 0u);
  EXPECT_DOUBLE_EQ(groups[2].percent(groups[2].start_off_graph), 100.0);
}

TEST(ReportStatistics, OpenLoopReplaysAndPlanReplaysAddUpPerGroup) {
  const std::vector<GroupStatistics> groups = group_statistics(reliability_records());
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].successes, 2u);
  EXPECT_EQ(groups[0].replayed_exact, 2u);
  using Counts = std::pair<std::size_t, std::size_t>;
  EXPECT_EQ(groups[0].open_loop.at(0.05), Counts(20, 19));
  EXPECT_EQ(groups[0].open_loop.at(0.2), Counts(20, 8));
  EXPECT_EQ(groups[1].replayed_exact, 0u);
  EXPECT_EQ(groups[1].replayed_assembled, 1u);
  EXPECT_TRUE(groups[1].open_loop.empty());
}

TEST(ReportStatistics, WilsonIntervalsOfProportions) {
  // Worked out by hand from the score interval's formula.
  const auto [low, high] = wilson_interval(19, 20);
  EXPECT_NEAR(low, 0.763864, 1e-6);
  EXPECT_NEAR(high, 0.991119, 1e-6);
  EXPECT_EQ(wilson_interval(0, 10).first, 0.0);
  EXPECT_NEAR(wilson_interval(0, 10).second, 0.277540, 1e-6);
  EXPECT_EQ(wilson_interval(10, 10).second, 1.0);
  EXPECT_EQ(wilson_interval(0, 0), std::make_pair(0.0, 1.0));
}

TEST(ReportCharts, BarsScaleWithTheirValues) {
  const sim::Rgb red{200, 30, 30};
  ChartSpec spec;
  spec.title = "bars";
  spec.y_label = "success (%)";
  spec.categories = {"a", "b"};
  spec.series = {{"one", red, {{100.0}, {50.0}}}};
  spec.y_min = 0.0;
  spec.y_max = 100.0;
  const cv::Mat image = draw_bar_chart(spec);
  ASSERT_EQ(image.size(), chart_size(spec));
  EXPECT_EQ(image.rows, kChartHeight);
  EXPECT_EQ(image.cols, kChartMinWidth);
  // The tallest run of the bar colour in each half of the picture.
  const auto tallest = [&](int from, int to) {
    int best = 0;
    for (int col = from; col < to; ++col) {
      int run = 0;
      for (int row = 0; row < image.rows; ++row) run += sim::pixel_rgb(image, col, row) == red;
      best = std::max(best, run);
    }
    return best;
  };
  const int full = tallest(image.cols / 4, image.cols / 2);
  const int half = tallest(image.cols / 2, image.cols);
  EXPECT_GT(full, 250);  // most of the plot's height
  EXPECT_NEAR(static_cast<double>(half), full / 2.0, 3.0);
}

TEST(ReportCharts, CountsTheXTitleAndIntervalsAreDrawn) {
  const sim::Rgb red{200, 30, 30};
  ChartSpec spec;
  spec.title = "bars";
  spec.y_label = "success (%)";
  spec.categories = {"a"};
  spec.series = {{"one", red, {{50.0}}}};
  spec.y_min = 0.0;
  spec.y_max = 100.0;
  const cv::Mat plain = draw_bar_chart(spec);
  // Dark pixels in rows [from, to) of a picture.
  const auto ink = [](const cv::Mat& image, int from, int to) {
    int n = 0;
    for (int row = from; row < to; ++row) {
      for (int col = 0; col < image.cols; ++col) n += sim::pixel_rgb(image, col, row).g < 128;
    }
    return n;
  };
  spec.x_label = "cubes in the target (n)";
  spec.series[0].counts = {20};
  spec.series[0].intervals = {std::pair{30.0, 70.0}};
  const cv::Mat full = draw_bar_chart(spec);
  ASSERT_EQ(full.size(), plain.size());
  const int bottom = full.rows - 96;  // the plot's lower edge
  EXPECT_GT(ink(full, bottom + 4, bottom + 20), ink(plain, bottom + 4, bottom + 20));  // the count row
  EXPECT_GT(ink(full, bottom + 70, full.rows), ink(plain, bottom + 70, full.rows));    // the x title
  EXPECT_EQ(ink(plain, bottom + 70, full.rows), 0);
  // The error bar reaches above the bar's top (50 %) to 70 % of the plot's height.
  const int plot_height = full.rows - 96 - 74;
  const int above_bar = bottom - static_cast<int>(0.6 * plot_height);
  EXPECT_GT(ink(full, above_bar - 3, above_bar + 3), ink(plain, above_bar - 3, above_bar + 3));
}

// The SVG is the PNG's layout as vector shapes: the same bars (heights in proportion), texts
// and error bar, in a document the size of the picture.
TEST(ReportCharts, TheSvgDrawsWhatThePngDraws) {
  ChartSpec spec;
  spec.title = "success <by n>";
  spec.y_label = "success (%)";
  spec.x_label = "cubes in the target (n)";
  spec.categories = {"a", "b"};
  spec.series = {{"one", {200, 30, 30}, {{100.0}, {50.0}}, {20, 10}, {std::pair{90.0, 100.0}, std::pair{30.0, 70.0}}}};
  spec.y_min = 0.0;
  spec.y_max = 100.0;
  const std::string svg = bar_chart_svg(spec);
  const cv::Size size = chart_size(spec);
  EXPECT_THAT(svg, HasSubstr(fmt::format("width=\"{}\" height=\"{}\"", size.width, size.height)));
  EXPECT_THAT(svg, HasSubstr(">success &lt;by n&gt;</text>"));
  EXPECT_THAT(svg, HasSubstr(">cubes in the target (n)</text>"));
  EXPECT_THAT(svg, HasSubstr("rotate(-90)"));
  EXPECT_THAT(svg, HasSubstr(">20</text>"));
  EXPECT_EQ(svg.rfind("</svg>\n"), svg.size() - 7);
  // Each bar is a polygon in the series' colour, from the axis up: heights 2 to 1.
  std::vector<double> heights;
  const std::regex bar(R"re(<polygon points="[\d.]+,([\d.]+) [\d.]+,[\d.]+ [\d.]+,([\d.]+) [\d.]+,[\d.]+" fill="#c81e1e"/>)re");
  for (auto m = std::sregex_iterator(svg.begin(), svg.end(), bar); m != std::sregex_iterator(); ++m) {
    heights.push_back(std::stod((*m)[2]) - std::stod((*m)[1]));
  }
  ASSERT_EQ(heights.size(), 3u);  // the legend's swatch, then the two bars
  EXPECT_GT(heights[1], 250.0);
  EXPECT_NEAR(heights[2], heights[1] / 2.0, 0.2);
}

TEST(ReportCharts, ManyCategoriesWidenTheChart) {
  ChartSpec spec;
  spec.title = "shapes";
  spec.y_label = "cost (rad)";
  for (int i = 0; i < 17; ++i) spec.categories.push_back("plus-checkerboard");
  for (const char* name : {"min-dist", "grow-largest", "grow-smallest"}) {
    spec.series.push_back({name, {10, 20, 30}, std::vector<std::vector<double>>(17, {1.0, 2.0, 3.0, 4.0, 9.0})});
  }
  const cv::Size size = chart_size(spec);
  EXPECT_GT(size.width, 17 * 3 * 26);
  EXPECT_EQ(size.height, kChartHeight);
  const cv::Mat image = draw_box_plot(spec);
  EXPECT_EQ(image.size(), size);
}

class MmcReport : public ::testing::Test {
 protected:
  testing::TempDir dir_;
  std::filesystem::path results_ = dir_.path() / "results.jsonl";
  std::filesystem::path out_ = dir_.path() / "report";
};

TEST_F(MmcReport, TablesHoldTheNumbersOfTheResults) {
  write_lines(results_, size_records());
  write_lines(dir_.path() / "reliability.jsonl", reliability_records());
  const auto r = testing::run_mmc({"report", results_.string(), (dir_.path() / "reliability.jsonl").string(), "--out", out_.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = testing::file_text(out_ / "report.md");
  EXPECT_THAT(md, HasSubstr("11 results from"));
  // n=5 min-dist: times 1, 2, 3, 4 (median 2.5, mean 2.5, p90 3.7), one timeout, costs 10, 20, 30
  // and as many steps.
  EXPECT_THAT(md, HasSubstr("| n=5 | min-dist | 4 | 75.0 | 25.0 | 0.0 | 0.0 | 2.5 | 2.5 | 3.7 | 1.25 | 20 | 20 | 5 | 2.5 | 4 | 3/3 |"));
  EXPECT_THAT(md, HasSubstr("| n=5 | grow-largest | 2 | 50.0 | 0.0 | 0.0 | 50.0 | 1 | 1 | 1.4 | 0.5 | 7 | 7 | 4 | 2 | 4 | 1/1 |"));
  // A start outside the graph is counted in its own column; nothing succeeded, so no cost.
  EXPECT_THAT(md, HasSubstr("start not in graph %"));
  EXPECT_THAT(md, HasSubstr("| n=6 | min-dist | 1 | 0.0 | 0.0 | 100.0 | 0.0 | 0.001 | 0.001 | 0.001 | 0.0005 | – | – | 0 | 0 | – | 0/0 |"));
  // Summary: 5 min-dist instances of the size suite, 3 successes, 1 timeout, median time 2 s.
  EXPECT_THAT(md, HasSubstr("| size | min-dist | 5 | 60.0 | 20.0 | 2 | n=6 (0.0) |"));
  EXPECT_THAT(md, HasSubstr("| time limit | 1 | 0 |"));
  EXPECT_THAT(md, HasSubstr(std::string("| ") + kNoOptions + " | 0 | 1 |"));
  // Open-loop replays per displacement, with Wilson intervals; n=10 was not replayed open-loop.
  EXPECT_THAT(md, HasSubstr("| point | strategy | plans | 0.05 r_C: assembled % [95 % CI] | 0.2 r_C: assembled % [95 % CI] |"));
  EXPECT_THAT(md, HasSubstr("| n=8 | min-dist | 2 | 95.0 [76.4, 99.1] of 20 | 40.0 [21.9, 61.3] of 20 |"));
  EXPECT_THAT(md, HasSubstr("| n=10 | min-dist | 1 | – | – |"));
  EXPECT_THAT(md, HasSubstr("| 0/1 |"));  // n=10's plan did not replay exactly
  for (const char* chart : {"size_success.png", "size_time.png", "size_cost.png", "reliability_time.png"}) {
    EXPECT_THAT(md, HasSubstr(std::string("](") + chart + ")"));
    const cv::Mat image = cv::imread((out_ / chart).string());
    ASSERT_FALSE(image.empty()) << chart;
    EXPECT_EQ(image.rows, kChartHeight) << chart;
    EXPECT_EQ(image.cols, kChartMinWidth) << chart;
  }
}

TEST_F(MmcReport, HardwareInTheLoopRunsGetASectionOfTheirOwn) {
  // Three runs of one profile at n=3: one assembled (by the truth), one not, and one assembled
  // after the hand pulled cubes apart, which does not count as unaided.
  const auto profile = std::filesystem::path(MMC_SOURCE_DIR) / "tools/examples/lab/sim_lab.json";
  const std::vector<hil::HilInstance> runs = hil::hil_instances({profile}, {3}, 3, 1);
  std::ofstream out(results_);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    hil::HilRecord r;
    r.instance = runs[k];
    r.timeout_s = 600;
    r.assembled = k != 1;
    r.failure = k != 1 ? "" : "the true table does not hold the target";
    r.separations = k == 2 ? 1 : 0;
    r.lab_time_s = 100.0 + 100.0 * static_cast<double>(k);
    r.wall_time_s = 40.0;
    r.plans = 1 + static_cast<int>(k);
    r.local_replans = 2;
    out << hil::to_json(r).dump() << "\n";
  }
  out.close();
  const auto r = testing::run_mmc({"report", results_.string(), "--out", out_.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string md = testing::file_text(out_ / "report.md");
  EXPECT_THAT(md, HasSubstr("## Hardware in the loop"));
  EXPECT_THAT(md, HasSubstr("| sim_lab | 3 | 3 | 66.7 [20.8, 93.9] | 33.3 [6.1, 79.2] | 200 | 40 | 2 | 0 | 2 | 0.333 |"));
  EXPECT_THAT(md, HasSubstr("| the true table does not hold the target | 1 |"));
}

TEST_F(MmcReport, MalformedLinesNameFileAndLine) {
  write_lines(results_, size_records());
  std::ofstream(results_, std::ios::app) << "{\"key\": 3}\n";
  const auto r = testing::run_mmc({"report", results_.string(), "--out", out_.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(results_.string() + ":8"));
  EXPECT_FALSE(std::filesystem::exists(out_ / "report.md"));
}

TEST_F(MmcReport, AnInstanceGivenTwiceIsAnError) {
  write_lines(results_, size_records());
  const auto again = dir_.path() / "again.jsonl";
  write_lines(again, {size_records()[2]});
  const auto r = testing::run_mmc({"report", results_.string(), again.string(), "--out", out_.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(again.string() + ":1"));
  EXPECT_THAT(r.err, HasSubstr(results_.string() + ":3"));
}

TEST_F(MmcReport, AnIncompleteLastLineIsSkippedWithANote) {
  write_lines(results_, size_records());
  std::ofstream(results_, std::ios::app) << planner::to_json(size_records()[0]).dump().substr(0, 120);
  const auto r = testing::run_mmc({"report", results_.string(), "--out", out_.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr(results_.string() + ":8 is an incomplete last line"));
  EXPECT_THAT(testing::file_text(out_ / "report.md"), HasSubstr("7 results from"));
}

// A garbage file read as one incomplete last line, and a folder as an empty file, both gave a
// report and exit 0. Neither holds a result: exit 2 naming it. So is a file of no results, and a
// last line that is not the beginning of a record, even without its newline.
TEST_F(MmcReport, GarbageFilesFoldersAndEmptyFilesExitTwoNamingThem) {
  write_lines(results_, size_records());
  const auto garbage = dir_.path() / "garbage.jsonl";
  std::ofstream(garbage) << "this is not a results file";
  const auto folder = dir_.path() / "folder";
  std::filesystem::create_directories(folder);
  for (const auto& [file, error] : std::vector<std::pair<std::filesystem::path, std::string>>{
           {garbage, garbage.string() + ":1: not a JSON object"},
           {folder, folder.string() + ": a directory, not a results file"}}) {
    const auto r = testing::run_mmc({"report", results_.string(), file.string(), "--out", out_.string()});
    EXPECT_EQ(r.exit_code, 2) << file;
    EXPECT_THAT(r.err, HasSubstr(error));
    EXPECT_FALSE(std::filesystem::exists(out_ / "report.md"));
  }
  const auto empty = dir_.path() / "empty.jsonl";
  std::ofstream(empty) << "\n\n";
  const auto cut_only = dir_.path() / "cut.jsonl";
  std::ofstream(cut_only) << planner::to_json(size_records()[0]).dump().substr(0, 120);
  const auto junk_end = dir_.path() / "junk_end.jsonl";
  std::filesystem::copy_file(results_, junk_end);
  std::ofstream(junk_end, std::ios::app) << "x}";
  for (const auto& [file, error] : std::vector<std::pair<std::filesystem::path, std::string>>{
           {empty, empty.string() + ": no results in it (it is empty)"},
           {cut_only, cut_only.string() + ": no results in it (only an incomplete line)"},
           {junk_end, junk_end.string() + ":8: not a JSON object"}}) {
    EXPECT_THAT(testing::user_error_of([&] { load_results({file}); }), HasSubstr(error));
  }
}

TEST_F(MmcReport, MissingFilesAndArgumentsExitTwo) {
  const auto missing = testing::run_mmc({"report", (dir_.path() / "none.jsonl").string(), "--out", out_.string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_THAT(missing.err, HasSubstr("none.jsonl"));
  const auto no_files = testing::run_mmc({"report", "--out", out_.string()});
  EXPECT_EQ(no_files.exit_code, 2);
  EXPECT_THAT(no_files.err, HasSubstr("RESULTS.jsonl"));
  write_lines(results_, size_records());
  const auto no_out = testing::run_mmc({"report", results_.string()});
  EXPECT_EQ(no_out.exit_code, 2);
  EXPECT_THAT(no_out.err, HasSubstr("--out"));
}

}  // namespace
}  // namespace mmc::tools
