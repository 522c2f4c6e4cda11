#pragma once
// `mmc report`: experiment results files in, a markdown report with charts out.
//
// DIR/report.md holds, per suite, the charts (success rate, planning time and cost per
// parameter point, one bar or box per strategy), a table per parameter point and strategy
// (instances; success, timeout and other-failure shares; median, mean and 90th percentile of
// the planning time; medians of cost, n_local, n_config and plan-stack size), the failure
// reasons, and the open-loop replays of the plans with Wilson intervals. Hardware-in-the-loop
// results (mmc experiment --suite hil) get a section of their own: per lab profile and target
// size, the runs assembled by the simulator's truth with Wilson intervals, lab and wall time,
// plans, replans and joins planned again, and why runs failed. The charts are
// DIR/<suite>_success.png, _time.png and _cost.png.

#include <cstddef>
#include <filesystem>
#include <vector>

#include "planner/experiment_record.hpp"
#include "tools/analysis/hil/hil_record.hpp"

namespace mmc::tools {

struct ResultsSource {
  std::filesystem::path path;
  std::size_t records = 0;
  std::size_t incomplete_line = 0;  // an incomplete last line (a run still writing, or killed), skipped; 0: none
};

struct LoadedResults {
  std::vector<planner::ExperimentRecord> records;
  std::vector<hil::HilRecord> hil_records;
  std::vector<ResultsSource> sources;
};

/// Reads every file in order. A malformed line is a UserError naming file and line; so is an
/// instance key met twice (in one file or across files), naming both places, since counting
/// an instance twice would bias the statistics. A directory, or a file without a single result
/// (empty, or only an incomplete line), is a UserError naming it.
LoadedResults load_results(const std::vector<std::filesystem::path>& files);

/// Writes DIR/report.md and its charts (creating DIR); returns the path of report.md.
std::filesystem::path write_report(const LoadedResults& results, const std::filesystem::path& dir);

}  // namespace mmc::tools
