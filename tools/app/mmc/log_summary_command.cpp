// mmc log-summary log.lcm: what happened in a recorded run.

#include <iostream>

#include "tools/app/cli/arg_parser.hpp"
#include "tools/lab/lcm_log/log_summary.hpp"
#include "tools/app/mmc/commands.hpp"

namespace mmc::tools {

int run_log_summary(const Args& args) {
  cli::ArgParser p("mmc log-summary", "Summarise an LCM event log: messages, rates and bytes per channel, the plans "
                                      "(MMC_PLAN), how the tracked workspace changed (MMC_STATE), the nodes' last "
                                      "heartbeats and the last measured coil currents.");
  p.add_positional("log", "the log file (mmc record, lcm-logger)");
  p.add_option("--changes", "N", "list at most N changes of the tracked workspace", "20", cli::Range::at_least(2));
  p.add_flag("--json", "print one JSON object (every state change) instead of text");
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  const lcm_log::LogSummary summary = lcm_log::summarize_log(p.positional("log"));
  if (p.flag("--json")) {
    std::cout << lcm_log::to_json(summary).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  } else {
    lcm_log::print_summary(std::cout, summary, static_cast<std::size_t>(p.get_int("--changes")));
  }
  return cli::kExitOk;
}

}  // namespace mmc::tools
