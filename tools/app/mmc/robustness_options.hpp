#pragma once
// The options mmc plan and mmc experiment share: the effort spent on shorter plans
// (--improve), and about plans on a table that is not the model, the planner's
// robustness check (--robust-replays, --robust-perturbation) and the open-loop replays that
// measure a finished plan (--replays, --open-loop).

#include <string>
#include <vector>

#include "planner/global_planner.hpp"
#include "tools/app/cli/arg_parser.hpp"

namespace mmc::tools {

/// Declares --improve (planner::SearchEffort).
void add_search_effort_options(cli::ArgParser& p);
planner::SearchEffort search_effort(const cli::ArgParser& p);

void add_robustness_options(cli::ArgParser& p);
planner::RobustnessOptions robustness_options(const cli::ArgParser& p);

struct OpenLoopRequest {
  int replays = 0;
  std::vector<double> perturbations_rc;  // empty when replays is 0
};

/// Declares --replays and --open-loop; `defaults` tells in the help what they are without them.
void add_open_loop_options(cli::ArgParser& p, const std::string& defaults);
/// Reads them, with these defaults when absent.
OpenLoopRequest open_loop_request(const cli::ArgParser& p, int default_replays, const std::string& default_list);

/// Splits "a,b,c" at the commas; an item given twice is a UsageError naming `what`.
std::vector<std::string> split_list(const std::string& text, const std::string& what);

}  // namespace mmc::tools
