#include "tools/analysis/report/experiment_report.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/json_lines.hpp"
#include "core/json_reader.hpp"
#include "planner/results_file.hpp"
#include "sim/render/picture.hpp"
#include "tools/analysis/report/charts.hpp"
#include "tools/analysis/report/experiment_statistics.hpp"

namespace mmc::tools {
namespace {

using planner::ExperimentRecord;

// Time axes turn logarithmic when the times span more than this factor.
constexpr double kLogSpan = 30.0;

using planner::Strategy;

std::string name_of(Strategy s) { return std::string(planner::to_string(s)); }
std::string name_of(planner::Suite s) { return std::string(planner::to_string(s)); }

sim::Rgb strategy_colour(Strategy strategy) {
  // The first three colours of the common "tab10" palette: told apart also by most colour-blind readers.
  switch (strategy) {
    case planner::Strategy::kMinDist: return {31, 119, 180};
    case planner::Strategy::kGrowLargest: return {255, 127, 14};
    case planner::Strategy::kGrowSmallest: return {44, 160, 44};
  }
  return {0, 0, 0};
}

std::string percent_text(double v) { return fmt::format("{:.1f}", v); }
// Three significant digits, without an exponent for the sizes met here.
std::string value_text(double v) { return std::abs(v) >= 1000.0 ? fmt::format("{:.0f}", v) : fmt::format("{:.3g}", v); }
std::string median_text(const std::vector<double>& v) { return v.empty() ? "–" : value_text(quantile(v, 0.5)); }

std::string row(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& c : cells) line += " " + c + " |";
  return line + "\n";
}

// A table header whose first `text_columns` columns are left-aligned and the rest, numbers, right-aligned.
std::string header(const std::vector<std::string>& cells, std::size_t text_columns = 2) {
  std::string rule = "|";
  for (std::size_t i = 0; i < cells.size(); ++i) rule += i < text_columns ? "---|" : "--:|";
  return row(cells) + rule + "\n";
}

struct SuiteView {
  planner::Suite suite = planner::Suite::kSize;
  std::string name;
  std::vector<const GroupStatistics*> groups;
  std::vector<std::string> points;   // labels, by point index
  std::vector<Strategy> strategies;  // in strategy order
};

std::vector<SuiteView> suite_views(const std::vector<GroupStatistics>& groups) {
  std::vector<SuiteView> views;
  for (const GroupStatistics& g : groups) {
    if (views.empty() || views.back().suite != g.suite) views.push_back({g.suite, name_of(g.suite), {}, {}, {}});
    SuiteView& v = views.back();
    v.groups.push_back(&g);
    // Groups come by point, so a new label is the next point.
    if (v.points.empty() || v.points.back() != g.point.label) v.points.push_back(g.point.label);
    if (std::find(v.strategies.begin(), v.strategies.end(), g.strategy) == v.strategies.end()) v.strategies.push_back(g.strategy);
  }
  for (SuiteView& v : views) std::sort(v.strategies.begin(), v.strategies.end());
  return views;
}

using GroupValues = std::function<std::vector<double>(const GroupStatistics&)>;
using GroupCount = std::function<std::size_t(const GroupStatistics&)>;
using GroupInterval = std::function<std::optional<std::pair<double, double>>(const GroupStatistics&)>;

// What a suite's points are: the x axis title of its charts.
std::string points_title(planner::Suite suite) {
  switch (suite) {
    case planner::Suite::kSize: return "cubes in the target (n)";
    case planner::Suite::kShapes: return "target shape and colouring";
    case planner::Suite::kWorkspace: return "workspace, width x height (r_C)";
    case planner::Suite::kRatio: return "red cubes of the target (n_red)";
    case planner::Suite::kReliability: return "cubes in the target (n)";
  }
  return "";
}

// One series per strategy; `count` gives the n shown under each box or bar, `interval` an
// error bar over it.
ChartSpec chart(const SuiteView& view, std::string title, std::string y_label, const GroupValues& values,
                const GroupCount& count, const GroupInterval& interval = {}) {
  ChartSpec spec;
  spec.title = std::move(title);
  spec.y_label = std::move(y_label);
  spec.x_label = points_title(view.suite);
  spec.categories = view.points;
  for (const Strategy strategy : view.strategies) {
    ChartSeries series{name_of(strategy), strategy_colour(strategy), std::vector<std::vector<double>>(view.points.size())};
    series.counts.assign(view.points.size(), 0);
    series.intervals.assign(view.points.size(), std::nullopt);
    for (const GroupStatistics* g : view.groups) {
      if (g->strategy != strategy) continue;
      const auto at = static_cast<std::size_t>(std::find(view.points.begin(), view.points.end(), g->point.label) - view.points.begin());
      series.values[at] = values(*g);
      series.counts[at] = count(*g);
      if (interval) series.intervals[at] = interval(*g);
    }
    spec.series.push_back(std::move(series));
  }
  return spec;
}

// Writes the suite's three charts into `dir`; returns their markdown.
std::string charts(const SuiteView& view, const std::filesystem::path& dir) {
  ChartSpec success = chart(
      view, view.name + ": success rate (error bars: Wilson 95 % interval)", "success (%)",
      [](const GroupStatistics& g) { return std::vector<double>{g.percent(g.successes)}; },
      [](const GroupStatistics& g) { return g.instances; },
      [](const GroupStatistics& g) {
        const auto [low, high] = wilson_interval(g.successes, g.instances);
        return std::optional<std::pair<double, double>>{{100.0 * low, 100.0 * high}};
      });
  success.y_min = 0.0;
  success.y_max = 100.0;

  ChartSpec time = chart(
      view, view.name + ": planning time, all instances", "planning time (s)",
      [](const GroupStatistics& g) { return g.planning_times; },
      [](const GroupStatistics& g) { return g.planning_times.size(); });
  std::vector<double> times;
  double limit = 0.0;
  for (const GroupStatistics* g : view.groups) {
    times.insert(times.end(), g->planning_times.begin(), g->planning_times.end());
    limit = std::max(limit, g->time_limit);
  }
  const double fastest = std::max(*std::min_element(times.begin(), times.end()), 1e-6);
  const double slowest = std::max(*std::max_element(times.begin(), times.end()), limit);
  time.log_y = slowest / fastest > kLogSpan;
  time.reference = ReferenceLine{limit, "time limit " + value_text(limit) + " s"};

  ChartSpec cost = chart(
      view, view.name + ": cost of the successful plans", "cost (rad)", [](const GroupStatistics& g) { return g.costs; },
      [](const GroupStatistics& g) { return g.costs.size(); });

  std::string md;
  for (const auto& [spec, kind, draw, svg] : {std::tuple{&success, "success", &draw_bar_chart, &bar_chart_svg},
                                               std::tuple{&time, "time", &draw_box_plot, &box_plot_svg},
                                               std::tuple{&cost, "cost", &draw_box_plot, &box_plot_svg}}) {
    const std::string name = view.name + "_" + kind;
    sim::write_png(dir / (name + ".png"), draw(*spec));
    write_text_file(dir / (name + ".svg"), svg(*spec));
    md += "![" + spec->title + "](" + name + ".png)\n";
  }
  return md;
}

std::string groups_table(const SuiteView& view) {
  const bool off_graph = std::any_of(view.groups.begin(), view.groups.end(),
                                     [](const GroupStatistics* g) { return g->start_off_graph > 0; });
  std::vector<std::string> columns = {"point", "strategy", "instances", "success %", "timeout %"};
  if (off_graph) columns.push_back("start not in graph %");
  for (const char* c : {"other failures %", "time median (s)", "time mean (s)", "time p90 (s)", "CPU median (s)", "cost median",
                        "steps median", "n_local median", "n_config median", "stack median", "replayed exactly"}) {
    columns.push_back(c);
  }
  std::string md = header(columns);
  for (const GroupStatistics* g : view.groups) {
    std::vector<std::string> cells = {g->point.label, name_of(g->strategy), std::to_string(g->instances), percent_text(g->percent(g->successes)),
                                      percent_text(g->percent(g->timeouts))};
    if (off_graph) cells.push_back(percent_text(g->percent(g->start_off_graph)));
    cells.push_back(percent_text(g->percent(g->other_failures)));
    cells.push_back(value_text(quantile(g->planning_times, 0.5)));
    cells.push_back(value_text(mean(g->planning_times)));
    cells.push_back(value_text(quantile(g->planning_times, 0.9)));
    cells.push_back(value_text(quantile(g->planning_cpus, 0.5)));
    cells.push_back(median_text(g->costs));
    cells.push_back(median_text(g->steps));
    cells.push_back(median_text(g->n_local));
    cells.push_back(median_text(g->n_config));
    cells.push_back(median_text(g->plan_stacks));
    cells.push_back(std::to_string(g->replayed_exact) + "/" + std::to_string(g->successes));
    md += row(cells);
  }
  return md;
}

std::string failures_table(const SuiteView& view) {
  std::map<std::string, std::map<Strategy, std::size_t>> counts;  // reason → strategy → count
  for (const GroupStatistics* g : view.groups) {
    for (const auto& [reason, n] : g->failures) counts[reason][g->strategy] += n;
  }
  if (counts.empty()) return "No failures.\n";
  std::vector<std::string> columns = {"failure (all points)"};
  for (const Strategy s : view.strategies) columns.push_back(name_of(s));
  std::string md = header(columns, 1);
  for (const auto& [reason, by_strategy] : counts) {
    std::vector<std::string> cells = {reason};
    for (const Strategy s : view.strategies) cells.push_back(std::to_string(by_strategy.contains(s) ? by_strategy.at(s) : 0));
    md += row(cells);
  }
  return md;
}

// Open-loop replays from moved starts, per displacement: the share that still assembles, with
// its Wilson 95 % interval.
std::string open_loop_table(const SuiteView& view) {
  std::set<double> levels;
  for (const GroupStatistics* g : view.groups) {
    for (const auto& [level, counts] : g->open_loop) levels.insert(level);
  }
  if (levels.empty()) return "";
  std::vector<std::string> columns = {"point", "strategy", "plans"};
  for (const double level : levels) columns.push_back(value_text(level) + " r_C: assembled % [95 % CI]");
  std::string md = "\nOpen-loop replays: every successful plan played as the coils would play it from its start with "
                   "every structure moved by up to the given displacement; the share of replays that still hold "
                   "the target.\n\n" + header(columns, 2);
  for (const GroupStatistics* g : view.groups) {
    std::vector<std::string> cells = {g->point.label, name_of(g->strategy), std::to_string(g->successes)};
    for (const double level : levels) {
      const auto found = g->open_loop.find(level);
      if (found == g->open_loop.end() || found->second.first == 0) {
        cells.push_back("–");
        continue;
      }
      const auto [replays, assembled] = found->second;
      const auto [low, high] = wilson_interval(assembled, replays);
      cells.push_back(percent_text(100.0 * static_cast<double>(assembled) / static_cast<double>(replays)) + " [" +
                      percent_text(100.0 * low) + ", " + percent_text(100.0 * high) + "] of " + std::to_string(replays));
    }
    md += row(cells);
  }
  return md;
}

// Hardware in the loop: per profile and size, the runs the true table says assembled, with
// their Wilson 95 % interval — all of them, and those no hand helped —, lab and wall time, plans,
// replans, local replans and separations by hand; and why the others failed.
std::string hil_section(const std::vector<hil::HilRecord>& records) {
  std::map<std::pair<std::string, int>, std::vector<const hil::HilRecord*>> groups;
  std::map<std::string, std::size_t> failures;
  for (const hil::HilRecord& r : records) {
    groups[{r.instance.profile, r.instance.cubes}].push_back(&r);
    if (!r.assembled) ++failures[r.failure];
  }
  std::string md = "\n## Hardware in the loop\n\nClosed-loop runs of mmcd on simulated tables (lab profiles), each judged "
                   "by the simulator's truth (MMC_SIM_TRUTH at the end of the run). Times are medians over all runs of "
                   "a row; plans, replans (after departures) and local replans (joins planned again after a drift) "
                   "are means. Unaided: assembled with no structure pulled apart by the table's emulated hand.\n\n" +
                   header({"profile", "n", "runs", "assembled % [95 % CI]", "unaided % [95 % CI]", "lab time median (s)",
                           "wall time median (s)", "plans mean", "replans mean", "local replans mean",
                           "separations mean"});
  for (const auto& [key, runs] : groups) {
    std::size_t assembled = 0, unaided = 0;
    std::vector<double> lab, wall;
    double plans = 0.0, replans = 0.0, local = 0.0, separations = 0.0;
    for (const hil::HilRecord* r : runs) {
      assembled += r->assembled;
      unaided += r->assembled && r->separations == 0;
      separations += r->separations;
      lab.push_back(r->lab_time_s);
      wall.push_back(r->wall_time_s);
      plans += r->plans;
      replans += r->replans;
      local += r->local_replans;
    }
    const double n = static_cast<double>(runs.size());
    const auto share = [&](std::size_t k) {
      const auto [low, high] = wilson_interval(k, runs.size());
      return percent_text(100.0 * static_cast<double>(k) / n) + " [" + percent_text(100.0 * low) + ", " +
             percent_text(100.0 * high) + "]";
    };
    md += row({key.first, std::to_string(key.second), std::to_string(runs.size()), share(assembled), share(unaided),
               value_text(quantile(lab, 0.5)), value_text(quantile(wall, 0.5)), value_text(plans / n),
               value_text(replans / n), value_text(local / n), value_text(separations / n)});
  }
  if (failures.empty()) return md + "\nEvery run assembled.\n";
  md += "\n" + header({"why a run failed", "runs"}, 1);
  for (const auto& [why, count] : failures) md += row({why, std::to_string(count)});
  return md;
}

// Per suite and strategy over all points, with the point of the lowest success rate: the
// first place to look.
std::string summary_table(const std::vector<SuiteView>& views) {
  std::string md = header({"suite", "strategy", "instances", "success %", "timeout %", "time median (s)", "hardest point (success %)"});
  for (const SuiteView& v : views) {
    for (const Strategy strategy : v.strategies) {
      std::size_t instances = 0, successes = 0, timeouts = 0;
      std::vector<double> times;
      const GroupStatistics* hardest = nullptr;
      for (const GroupStatistics* g : v.groups) {
        if (g->strategy != strategy) continue;
        instances += g->instances;
        successes += g->successes;
        timeouts += g->timeouts;
        times.insert(times.end(), g->planning_times.begin(), g->planning_times.end());
        if (!hardest || g->percent(g->successes) < hardest->percent(hardest->successes)) hardest = g;
      }
      const auto share = [&](std::size_t n) { return percent_text(100.0 * static_cast<double>(n) / static_cast<double>(instances)); };
      md += row({v.name, name_of(strategy), std::to_string(instances), share(successes), share(timeouts), value_text(quantile(times, 0.5)),
                 hardest->point.label + " (" + percent_text(hardest->percent(hardest->successes)) + ")"});
    }
  }
  return md;
}

}  // namespace

LoadedResults load_results(const std::vector<std::filesystem::path>& files) {
  LoadedResults loaded;
  std::map<std::string, std::string> seen;  // key → "file:line"
  for (const std::filesystem::path& path : files) {
    const JsonLinesContents contents = read_json_lines(path, "a results file");
    // A file of no results is not what was meant (a garbage file once read as an incomplete line).
    if (contents.lines.empty()) {
      throw UserError(path.string() + ": no results in it (" +
                      (contents.incomplete_line != 0 ? "only an incomplete line" : "it is empty") +
                      "); give the JSON Lines files of mmc experiment");
    }
    loaded.sources.push_back({path, contents.lines.size(), contents.incomplete_line});
    for (const JsonLine& line : contents.lines) {
      const std::string where = path.string() + ":" + std::to_string(line.line);
      const JsonReader in(line.value, where);
      std::string key;
      if (hil::is_hil_record(line.value)) {
        loaded.hil_records.push_back(hil::hil_record_from_json(in));
        key = loaded.hil_records.back().instance.key();
      } else {
        loaded.records.push_back(planner::experiment_record_from_json(in));
        key = loaded.records.back().instance.key();
      }
      const auto [it, fresh] = seen.emplace(key, where);
      if (!fresh) throw UserError(where + ": instance " + key + " is already at " + it->second + "; give every result once");
    }
  }
  return loaded;
}

std::filesystem::path write_report(const LoadedResults& results, const std::filesystem::path& dir) {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) throw UserError(dir.string() + ": cannot create the report folder: " + error.message());

  std::ostringstream md;
  md << "# Experiment report\n\n" << results.records.size() + results.hil_records.size() << " results from:\n\n";
  for (const ResultsSource& s : results.sources) {
    md << "* `" << s.path.string() << "`: " << s.records << " results";
    if (s.incomplete_line != 0) md << " (incomplete line " << s.incomplete_line << " skipped: a run still writing, or killed)";
    md << "\n";
  }
  md << "\nShares are over all instances of a row. Planning time, n_local (local plans simulated) and n_config "
        "(configurations explored) are over all instances, a timed-out one with the time it took; cost (rad), "
        "steps (rotations plus walking cycles; records from before steps were recorded are left out) and stack "
        "(local plans in the final plan) are over the successful plans. \"Replayed exactly\": the "
        "successful plans whose motions, replayed from the start in one simulated world, end bit for bit "
        "where the plan says (and so hold the target). Quantiles interpolate "
        "linearly between order statistics. Boxes span the quartiles with the median marked; whiskers reach "
        "the furthest points within 1.5 interquartile ranges; rings are the points beyond.\n";
  if (results.records.empty() && results.hil_records.empty()) {
    md << "\nNo results.\n";
  }
  const std::vector<GroupStatistics> groups = group_statistics(results.records);
  const std::vector<SuiteView> views = suite_views(groups);
  if (!views.empty()) md << "\n## Summary\n\n" << summary_table(views);
  for (const SuiteView& view : views) {
    md << "\n## Suite " << view.name << "\n\n" << planner::suite_description(view.suite) << ".\n\n"
       << charts(view, dir) << "\n"
       << groups_table(view) << "\nFailures by reason:\n\n"
       << failures_table(view);
    md << open_loop_table(view);
  }
  if (!results.hil_records.empty()) md << hil_section(results.hil_records);
  const std::filesystem::path report = dir / "report.md";
  write_text_file(report, md.str());
  return report;
}

}  // namespace mmc::tools
