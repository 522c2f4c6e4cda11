// mmc experiment --suite S ...: plan the instances of an experiment suite into a JSON Lines file.

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "planner/experiment_runner.hpp"
#include "planner/experiment_suites.hpp"
#include "planner/local_planner_options.hpp"
#include "sim/sim_params.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/cli/progress_line.hpp"
#include "tools/app/mmc/commands.hpp"
#include "tools/analysis/hil/hil_runner.hpp"
#include "tools/app/mmc/robustness_options.hpp"

namespace mmc::tools {
namespace {

constexpr std::string_view kShardPlaceholder = "{shard}";

std::vector<planner::Strategy> strategies_of(const std::string& text) {
  std::vector<planner::Strategy> strategies;
  for (const std::string& name : split_list(text, "--strategies")) {
    const auto s = planner::parse_strategy(name);
    if (!s) {
      throw cli::UsageError("--strategies: unknown strategy \"" + name + "\" (expected min-dist, grow-largest or grow-smallest)");
    }
    strategies.push_back(*s);
  }
  return strategies;
}

std::optional<std::string> environment_variable(const std::string& name) {
  const char* value = std::getenv(name.c_str());
  return value ? std::optional<std::string>(value) : std::nullopt;
}

// "{shard}" in the output path becomes ".shard-I-of-N" on a shard and nothing otherwise, so
// that shards of one command write files of their own.
std::string output_path(std::string pattern, planner::Shard shard) {
  const std::string tag = shard.count == 1 ? "" : ".shard-" + std::to_string(shard.index) + "-of-" + std::to_string(shard.count);
  for (std::size_t at = pattern.find(kShardPlaceholder); at != std::string::npos; at = pattern.find(kShardPlaceholder, at + tag.size())) {
    pattern.replace(at, kShardPlaceholder.size(), tag);
  }
  return pattern;
}

// One line, rewritten in place: "size: 34/720 (12 before) | 30 ok, 4 failed | 1m12s | ETA 23m05s".
void print_progress(cli::ProgressLine& out, const std::string& suite, const planner::RunProgress& p) {
  const std::size_t done = p.already_done + p.planned;
  const std::size_t left = p.total - done;
  std::string line = suite + ": " + std::to_string(done) + "/" + std::to_string(p.total);
  if (p.already_done > 0) line += " (" + std::to_string(p.already_done) + " before)";
  line += " | " + std::to_string(p.successes) + " ok, " + std::to_string(p.planned - p.successes) + " failed | " +
          cli::duration_text(p.elapsed_s);
  if (p.planned > 0 && left > 0) line += " | ETA " + cli::duration_text(p.elapsed_s / static_cast<double>(p.planned) * static_cast<double>(left));
  out.show(line);
}

// mmc experiment --suite hil: closed-loop runs of mmcd, each in its own network namespace.
int run_hil_suite(const Args& args) {
  cli::ArgParser p("mmc experiment --suite hil",
                   "Run mmcd in closed loop on simulated tables that are not the planner's model, one run per "
                   "lab profile, target size and sample, each in its own private network namespace, and append "
                   "one JSON object per run to a JSON Lines file; runs already in the file are skipped. A run is "
                   "judged by the recorded MMC_SIM_TRUTH, never by what mmcd believes.");
  p.add_option("--suite", "hil", "(this suite)");
  const std::filesystem::path examples = std::filesystem::read_symlink("/proc/self/exe").parent_path() / "../../tools/examples/lab";
  p.add_option("--profiles", "LIST", "comma-separated lab files (default: sim_lab.json, sim_lab_reference_friction.json "
                                    "and sim_lab_lab_like.json of tools/examples/lab/)");
  p.add_option("--sizes", "LIST", "comma-separated target sizes n (n_red = n/2)", "6,8");
  p.add_option("--samples", "K", "runs per profile and size", "20");
  p.add_option("--seed", "S", "base seed of the targets and starts", "1");
  p.add_option("--jobs", "J", "runs at once (each runs a lab of four processes)", "1", cli::Range::between(1, 64));
  p.add_option("--shard", "I/N", "run only the runs whose index is I modulo N (default: the SLURM job-array task)");
  p.add_option("--timeout", "S", "time limit of one run, wall-clock seconds", "900", cli::Range::above_up_to(0, 86400));
  p.add_option("--work", "DIR", "where runs are made and recorded", "hil-runs");
  p.add_flag("--keep-runs", "keep every run's folder (failed runs are always kept)");
  p.add_option("--out", "FILE.jsonl", "results file, appended to; {shard} as for the other suites", "hil{shard}.jsonl");
  p.add_flag("--dry-run", "print the runs, run nothing");
  if (!p.parse(args, std::cout)) return cli::kExitOk;

  std::vector<std::filesystem::path> profiles;
  if (p.has("--profiles")) {
    for (const std::string& name : split_list(p.get("--profiles"), "--profiles")) profiles.emplace_back(name);
  } else {
    for (const char* name : {"sim_lab.json", "sim_lab_reference_friction.json", "sim_lab_lab_like.json"}) {
      profiles.push_back(std::filesystem::weakly_canonical(examples / name));
    }
  }
  std::vector<int> sizes;
  for (const std::string& item : split_list(p.get("--sizes"), "--sizes")) {
    try {
      sizes.push_back(std::stoi(item));
    } catch (const std::exception&) {
      throw cli::UsageError("--sizes: \"" + item + "\" is not a number of cubes");
    }
  }
  const long long samples = p.get_int("--samples");
  if (samples < 1 || samples > 100000) throw cli::UsageError("--samples must be between 1 and 100000");
  const long long seed = p.get_int("--seed");
  if (seed < 0) throw cli::UsageError("--seed must not be negative");
  const long long jobs = p.get_int("--jobs");
  hil::HilSettings settings;
  settings.mmcd = std::filesystem::read_symlink("/proc/self/exe").parent_path() / "mmcd";
  settings.work_dir = p.get("--work");
  settings.timeout_s = p.get_double("--timeout");
  settings.keep_runs = p.flag("--keep-runs");
  const planner::Shard shard = p.has("--shard") ? planner::parse_shard(p.get("--shard"))
                                                : planner::shard_from_slurm(environment_variable).value_or(planner::Shard{});
  const std::string out = output_path(p.get("--out"), shard);
  const std::vector<hil::HilInstance> all = hil::hil_instances(profiles, sizes, static_cast<int>(samples), static_cast<std::uint64_t>(seed));
  std::vector<hil::HilInstance> mine;
  for (std::size_t i = static_cast<std::size_t>(shard.index); i < all.size(); i += static_cast<std::size_t>(shard.count)) mine.push_back(all[i]);
  if (p.flag("--dry-run")) {
    std::cout << "hil: " << all.size() << " runs, " << mine.size() << " in this shard, results in " << out << "\n";
    for (const hil::HilInstance& i : mine) std::cout << "  " << i.key() << "  (" << i.lab.string() << ")\n";
    return cli::kExitOk;
  }
  hil::HilProgress done;
  {
    cli::ProgressLine line;
    const auto began = std::chrono::steady_clock::now();
    done = hil::run_hil(mine, out, static_cast<int>(jobs), settings, [&](const hil::HilProgress& h) {
      if (!line.enabled()) return;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
      line.show("hil: " + std::to_string(h.already_done + h.run) + "/" + std::to_string(h.total) + " | " +
                std::to_string(h.assembled) + " assembled | " + cli::duration_text(s));
    });
  }
  std::cout << "hil: " << done.total << " runs, " << done.already_done << " already in " << out << ", " << done.run
            << " run (" << done.assembled << " assembled, judged by the simulator's truth)";
  if (done.interrupted > 0) std::cout << ", " << done.interrupted << " interrupted from outside (not recorded: run again to resume)";
  std::cout << "\n";
  return cli::kExitOk;
}

}  // namespace

int run_experiment(const Args& args) {
  // The hardware-in-the-loop suite runs the lab, not the planner: options of its own.
  for (std::size_t i = 0; i + 1 < args.size(); ++i) {
    if ((args[i] == "--suite" && args[i + 1] == "hil") || args[i] == "--suite=hil") return run_hil_suite(args);
  }
  cli::ArgParser p("mmc experiment",
                   "Plan every instance of an experiment suite and append one JSON object per instance "
                   "to a JSON Lines file; instances already in the file are skipped, so an interrupted "
                   "run is resumed by running the same command again.");
  p.add_option("--suite", planner::suite_names(), "the suite to run (required)");
  p.add_option("--samples", "K", "instances per parameter point and strategy", "10");
  p.add_option("--strategies", "LIST", "comma-separated strategies", "min-dist,grow-largest,grow-smallest");
  p.add_option("--timeout", "S", "planning time limit per instance, seconds", "600", cli::Range::above_up_to(0, 1e6));
  p.add_option("--jobs", "J", "instances planned at once, each on one thread", "1", cli::Range::between(1, 1024));
  p.add_option("--shard", "I/N", "plan only the instances whose index is I modulo N (default: the SLURM "
                                 "job-array task when SLURM_ARRAY_TASK_ID is set, else all)");
  p.add_option("--seed", "S", "base seed of the instances", "1");
  p.add_option("--points", "LIST", "comma-separated labels of the parameter points to run (default: all; "
                                   "--dry-run lists them)");
  p.add_flag("--contacts", "let cubes start side by side, as on the real table (default: every cube alone)");
  p.add_option("--out", "FILE.jsonl", "results file, appended to; {shard} becomes .shard-I-of-N on a shard and "
                                       "nothing otherwise (default: SUITE{shard}.jsonl, e.g. size.jsonl)");
  p.add_option("--local-options", "LOCAL.json", "local planner options (planner/local_planner_options.hpp)");
  add_search_effort_options(p);
  p.add_option("--params", "SIM.json", "simulator parameters (sim/sim_params.hpp)");
  add_robustness_options(p);
  add_open_loop_options(p, "default: 10 replays at 0.01,0.05,0.2,0.5 in the reliability suite, none otherwise; with "
                           "--replays, 0.05,0.2");
  p.add_flag("--dry-run", "print the points and instance counts, plan nothing");
  std::string epilog = "Suites:\n";
  for (const planner::Suite suite : planner::kAllSuites) {
    epilog += "  " + std::string(planner::to_string(suite)) + ": " + std::string(planner::suite_description(suite)) + "\n";
  }
  p.set_epilog(epilog +
      "\nEvery instance is fixed by the base seed, the suite, its point and its sample index, so shards, "
      "reruns and larger --samples add to the same file. With --jobs 1 the local planner runs its variants "
      "on threads; with more jobs every instance is planned on one thread. A progress line is shown on a "
      "terminal. Summarise with mmc report.");
  if (!p.parse(args, std::cout)) return cli::kExitOk;

  const std::string suite_name = p.get("--suite");
  const auto suite = planner::parse_suite(suite_name);
  if (!suite) throw cli::UsageError("--suite must be one of " + planner::suite_names() + ", not \"" + suite_name + "\"");
  planner::SuiteOptions suite_options;
  const long long samples = p.get_int("--samples");
  if (samples < 1 || samples > 1'000'000) throw cli::UsageError("--samples must be between 1 and 1000000");
  suite_options.samples = static_cast<int>(samples);
  suite_options.strategies = strategies_of(p.get("--strategies"));
  const long long seed = p.get_int("--seed");
  if (seed < 0) throw cli::UsageError("--seed must not be negative");
  suite_options.seed = static_cast<std::uint64_t>(seed);
  suite_options.allow_contacts = p.flag("--contacts");
  if (p.has("--points")) suite_options.points = split_list(p.get("--points"), "--points");

  planner::RunOptions run;
  run.planning.timeout_s = p.get_double("--timeout");
  run.planning.effort = search_effort(p);
  const long long jobs = p.get_int("--jobs");
  run.jobs = static_cast<int>(jobs);
  run.planning.robustness = robustness_options(p);
  if (p.has("--local-options")) run.planning.local = planner::read_local_planner_options_file(p.get("--local-options"));
  if (p.has("--params")) run.planning.sim = sim::read_sim_params_file(p.get("--params"));
  // Open-loop replays: on by default in the reliability suite, whose question they answer.
  const bool reliability = *suite == planner::Suite::kReliability;
  const OpenLoopRequest open_loop = open_loop_request(p, reliability ? 10 : 0, reliability ? "0.01,0.05,0.2,0.5" : "0.05,0.2");
  run.planning.open_loop_replays = open_loop.replays;
  run.planning.open_loop_perturbations_rc = open_loop.perturbations_rc;
  const planner::Shard shard = p.has("--shard") ? planner::parse_shard(p.get("--shard"))
                                                : planner::shard_from_slurm(environment_variable).value_or(planner::Shard{});
  const std::string out = output_path(p.has("--out") ? p.get("--out") : suite_name + "{shard}.jsonl", shard);

  const std::vector<planner::Instance> all = planner::suite_instances(*suite, suite_options);
  const std::vector<planner::Instance> mine = planner::shard_instances(all, shard);
  const std::string shard_text = std::to_string(shard.index) + "/" + std::to_string(shard.count);
  if (p.flag("--dry-run")) {
    std::cout << suite_name << ": " << all.size() << " instances, " << mine.size() << " in shard " << shard_text
              << ", results in " << out << "\npoints:";
    for (const planner::ParameterPoint& point : planner::suite_points(*suite)) std::cout << " " << point.label;
    std::cout << "\n";
    return cli::kExitOk;
  }

  planner::RunSummary summary;
  {
    cli::ProgressLine progress_line;
    if (progress_line.enabled()) {
      run.on_progress = [&](const planner::RunProgress& progress) { print_progress(progress_line, suite_name, progress); };
    }
    summary = planner::run_experiment(mine, out, run);
  }
  if (summary.dropped_line != 0) {
    std::cerr << "note: " << out << ":" << summary.dropped_line
              << " was an incomplete line left by an interrupted run; it was removed, and a run that includes\n"
              << "its instance plans it again\n";
  }
  const planner::RunProgress& done = summary.progress;
  std::cout << suite_name << " shard " << shard_text << ": " << done.total << " instances, " << done.already_done
            << " already in " << out << ", " << done.planned << " planned (" << done.successes << " succeeded) in "
            << cli::duration_text(done.elapsed_s) << "\n";
  return cli::kExitOk;
}

}  // namespace mmc::tools
