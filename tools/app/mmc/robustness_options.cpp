#include "tools/app/mmc/robustness_options.hpp"

#include <algorithm>
#include <cstdlib>

namespace mmc::tools {
namespace {

// A displacement in r_C: how far a structure of a real table might sit from the model's.
double displacement(const std::string& text, const std::string& flag) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(v > 0.0) || v > 5.0) {
    throw cli::UsageError(flag + ": \"" + text + "\" is not a displacement in r_C from 0 (excluded) to 5");
  }
  return v;
}

int count(long long v, const std::string& flag, long long max) {
  if (v < 0 || v > max) throw cli::UsageError(flag + " must be between 0 and " + std::to_string(max));
  return static_cast<int>(v);
}

}  // namespace

std::vector<std::string> split_list(const std::string& text, const std::string& what) {
  std::vector<std::string> items;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t comma = std::min(text.find(',', begin), text.size());
    std::string item = text.substr(begin, comma - begin);
    // A repeat would run, fit or record the same thing twice.
    if (std::find(items.begin(), items.end(), item) != items.end()) {
      throw cli::UsageError(what + ": \"" + item + "\" is in the list twice");
    }
    items.push_back(std::move(item));
    begin = comma + 1;
  }
  return items;
}

void add_search_effort_options(cli::ArgParser& p) {
  p.add_option("--improve", "N", "after the first plan, go on for N more local plans looking for a shorter one "
                                 "(branch and bound)", "0", cli::Range::between(0, 1000000));
}

planner::SearchEffort search_effort(const cli::ArgParser& p) {
  return {static_cast<int>(p.get_int("--improve"))};
}

void add_robustness_options(cli::ArgParser& p) {
  p.add_option("--robust-replays", "N", "keep a local plan only if it holds from N moved copies of its start (0: no check)", "4");
  p.add_option("--robust-perturbation", "RC", "how far those copies are moved, r_C", "0.1");
  p.add_option("--robust-deviation", "RC", "and how far from the plan a cube of them may end, r_C", "0.3");
}

planner::RobustnessOptions robustness_options(const cli::ArgParser& p) {
  planner::RobustnessOptions o;
  o.replays = count(p.get_int("--robust-replays"), "--robust-replays", 1000);
  o.perturbation_rc = displacement(p.get("--robust-perturbation"), "--robust-perturbation");
  o.max_deviation_rc = displacement(p.get("--robust-deviation"), "--robust-deviation");
  return o;
}

void add_open_loop_options(cli::ArgParser& p, const std::string& defaults) {
  p.add_option("--replays", "N", "replay every successful plan open-loop N times from its start with every structure "
                                 "moved by up to each --open-loop displacement (0: none)");
  p.add_option("--open-loop", "LIST", "displacements of those replays, r_C, comma-separated (" + defaults + ")");
}

OpenLoopRequest open_loop_request(const cli::ArgParser& p, int default_replays, const std::string& default_list) {
  OpenLoopRequest r;
  r.replays = count(p.has("--replays") ? p.get_int("--replays") : default_replays, "--replays", 10000);
  std::vector<double> perturbations;  // checked even when unused, as a typo is still one
  for (const std::string& item : split_list(p.has("--open-loop") ? p.get("--open-loop") : default_list, "--open-loop")) {
    perturbations.push_back(displacement(item, "--open-loop"));
  }
  if (r.replays > 0) r.perturbations_rc = std::move(perturbations);
  return r;
}

}  // namespace mmc::tools
