#pragma once
// Running experiment instances: in parallel, sharded over machines, resumable.
//
// Each instance is planned on one worker thread by itself, deterministically, and written as
// one self-contained line (planner/experiment_record.hpp) as soon as it is done. The lines are
// therefore in completion order, but which lines a run writes — and what they say, apart from
// the measured planning times — does not depend on the number of threads.
//
// Sharding: shard i of N takes the instances whose index in the full list is ≡ i (mod N), so
// N machines running the same command with i = 0…N−1 plan every instance exactly once. On a
// SLURM job array the shard comes from the array variables when none is given.
//
// Resuming: a run first reads its output file and skips every instance whose key is already
// there; a run killed half-way is restarted with the same command. An incomplete last line
// left by the kill is cut off and its instance planned again. A line whose key matches an
// instance of this run but that was planned with another time limit, or holds another
// instance under the same key (a different version of the generators), is an error: mixing
// them would make the statistics lie. So is a file that another run is writing (it is locked).

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/experiment_record.hpp"
#include "planner/experiment_suites.hpp"
#include "planner/local_planner_options.hpp"
#include "planner/search_effort.hpp"
#include "sim/sim_params.hpp"

namespace mmc::planner {

struct Shard {
  int index = 0;  // 0 ≤ index < count
  int count = 1;
  bool operator==(const Shard&) const = default;
};

/// "I/N" with 0 ≤ I < N. Throws UserError naming `what` (the flag) otherwise.
Shard parse_shard(std::string_view text, std::string_view what = "--shard");

/// Looks up an environment variable (std::getenv in the tools, a table in tests).
using EnvironmentLookup = std::function<std::optional<std::string>(const std::string& name)>;

/// The shard of a SLURM job-array task: SLURM_ARRAY_TASK_ID of SLURM_ARRAY_TASK_COUNT tasks,
/// or, without a count, of the tasks SLURM_ARRAY_TASK_MIN…SLURM_ARRAY_TASK_MAX (the task's
/// index counted from MIN; arrays with a step other than 1 need --shard). None outside a job
/// array; a UserError naming the variable when one is malformed or out of range.
std::optional<Shard> shard_from_slurm(const EnvironmentLookup& environment);

/// The instances of `shard`: those whose index in `instances` is ≡ shard.index (mod shard.count).
std::vector<Instance> shard_instances(const std::vector<Instance>& instances, Shard shard);

struct PlanningSettings {
  double timeout_s = 600.0;  // per instance, wall clock
  int lookahead_jobs = 2;    // GlobalPlannerOptions::jobs of each instance
  SearchEffort effort;
  LocalPlannerOptions local;
  RobustnessOptions robustness;
  sim::SimParams sim;
  /// Every successful plan is also replayed open-loop `open_loop_replays` times from its start
  /// moved by up to each of these displacements (r_C).
  std::vector<double> open_loop_perturbations_rc;
  int open_loop_replays = 0;
};

/// Plans one instance (on the calling thread, as `settings` say) and describes it as a record;
/// a successful plan is replayed from its start (the record's `replay`) and, as asked, from
/// moved starts (`open_loop`).
ExperimentRecord plan_instance(const Instance& instance, const PlanningSettings& settings);

struct RunProgress {
  std::size_t total = 0;         // instances of this run
  std::size_t already_done = 0;  // found in the output file
  std::size_t planned = 0;       // planned by this run so far
  std::size_t successes = 0;     // among the planned
  double elapsed_s = 0.0;        // since planning began
};

struct RunOptions {
  int jobs = 1;  // worker threads, each planning one instance at a time
  /// The local planner's variants run on threads of their own only with one job; with more,
  /// every instance is planned on its worker thread alone (the plans are the same either way).
  PlanningSettings planning;
  /// Called once before planning and after every instance, never concurrently.
  std::function<void(const RunProgress&)> on_progress;
};

struct RunSummary {
  RunProgress progress;            // at the end
  std::size_t dropped_line = 0;    // number of an incomplete last line cut off the output, or 0
};

/// Plans every instance of `instances` whose key is not yet in `output`, appending one line
/// each. Throws UserError for unreadable or inconsistent output files (see above); an error
/// while planning stops the run after the instances in progress and is rethrown.
RunSummary run_experiment(const std::vector<Instance>& instances, const std::filesystem::path& output,
                          const RunOptions& options);

}  // namespace mmc::planner
