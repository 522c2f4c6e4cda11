// mmc report results.jsonl [more.jsonl ...] --out DIR: tables and charts of experiment results.

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/mmc/commands.hpp"
#include "tools/analysis/report/experiment_report.hpp"

namespace mmc::tools {

int run_report(const Args& args) {
  cli::ArgParser p("mmc report",
                   "Summarise experiment results (the JSON Lines files of mmc experiment) as DIR/report.md: "
                   "per suite, charts of success rate, planning time and cost per parameter point and strategy, "
                   "and a table of success, timeout and failure shares, planning-time median, mean and 90th "
                   "percentile, and median cost, n_local, n_config and plan-stack size.");
  p.add_positional("RESULTS.jsonl", "results files (shards and reruns may be given together)", true);
  p.add_option("--out", "DIR", "folder for report.md and its PNG charts (required)");
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  const std::string dir = p.get("--out");
  std::vector<std::filesystem::path> files;
  for (const std::string& f : p.positionals("RESULTS.jsonl")) files.emplace_back(f);
  const LoadedResults results = load_results(files);
  for (const ResultsSource& s : results.sources) {
    if (s.incomplete_line != 0) {
      std::cerr << "note: " << s.path.string() << ":" << s.incomplete_line << " is an incomplete last line (a run still "
                << "writing, or killed); skipped\n";
    }
  }
  std::cout << write_report(results, dir).string() << ": " << results.records.size() + results.hil_records.size()
            << " results\n";
  return cli::kExitOk;
}

}  // namespace mmc::tools
