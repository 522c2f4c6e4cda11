// mmc study results.jsonl [more.jsonl ...] --out DIR: which parameters make assembly hard.

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "tools/analysis/report/experiment_report.hpp"
#include "tools/analysis/study/study.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/mmc/commands.hpp"

namespace mmc::tools {

int run_study(const Args& args) {
  cli::ArgParser p("mmc study",
                   "Answer which parameters make assembly hard, from experiment results (the JSON Lines files of mmc "
                   "experiment): per parameter point and strategy, success with Wilson 95 % intervals and median "
                   "planning time and cost with bootstrap intervals; a logistic regression of success and a regression "
                   "of log planning time on the instance features, ranked by effect size. Writes DIR/study.md and the "
                   "effect plots DIR/effects_success.svg and DIR/effects_time.svg.");
  p.add_positional("RESULTS.jsonl", "results files (shards and reruns may be given together)", true);
  p.add_required_option("--out", "DIR", "folder for study.md and its figures");
  p.add_option("--bootstrap", "K", "bootstrap resamples per interval", "2000", cli::Range{100, 100000});
  p.add_option("--seed", "S", "seed of the bootstrap", "1", cli::Range{0, 9007199254740991.0});
  p.add_option("--ridge", "L", "ridge penalty of the fits, on standardised features", "1", cli::Range{0, 1000});
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  std::vector<std::filesystem::path> files;
  for (const std::string& f : p.positionals("RESULTS.jsonl")) files.emplace_back(f);
  const LoadedResults results = load_results(files);
  StudyOptions options;
  options.bootstrap_replicates = static_cast<int>(p.get_int("--bootstrap"));
  options.seed = static_cast<std::uint64_t>(p.get_int("--seed"));
  options.ridge = p.get_double("--ridge");
  const Study study = analyse_study(results.records, options);
  std::cout << write_study(study, p.get("--out")).string() << ": " << study.records << " results\n" << study.answer << "\n";
  return cli::kExitOk;
}

}  // namespace mmc::tools
