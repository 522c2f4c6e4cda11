#include "planner/experiment_runner.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <map>
#include <mutex>

#include "core/error.hpp"
#include "core/structures.hpp"
#include "planner/global_planner.hpp"
#include "planner/plan_replay.hpp"
#include "planner/plan_robustness.hpp"
#include "planner/fork_join.hpp"
#include "planner/results_file.hpp"

namespace mmc::planner {
namespace {

using Clock = std::chrono::steady_clock;

std::optional<int> parse_int(std::string_view text) {
  int value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return value;
}

int slurm_int(const EnvironmentLookup& environment, const std::string& name) {
  const std::optional<std::string> text = environment(name);
  const std::optional<int> value = text ? parse_int(*text) : std::nullopt;
  if (!value) throw UserError("environment variable " + name + " must be an integer, not \"" + text.value_or("") + "\"");
  return *value;
}

// The lines already in the output, by key (the first of each key).
std::map<std::string, const ResultsLine*> by_key(const ResultsContents& contents) {
  std::map<std::string, const ResultsLine*> keys;
  for (const ResultsLine& line : contents.lines) keys.emplace(line.record.instance.key(), &line);
  return keys;
}

void check_consistent(const ResultsLine& line, const Instance& instance, const PlanningSettings& settings,
                      const std::filesystem::path& output) {
  const std::string where = output.string() + ":" + std::to_string(line.line) + ": " + instance.key();
  if (line.record.timeout_s != settings.timeout_s) {
    throw UserError(where + " was planned with a time limit of " + std::to_string(line.record.timeout_s) +
                    " s, this run uses " + std::to_string(settings.timeout_s) +
                    " s; use the same --timeout to resume, or another output file");
  }
  if (line.record.success) {
    bool same = line.record.open_loop.size() == (settings.open_loop_replays > 0 ? settings.open_loop_perturbations_rc.size() : 0);
    for (std::size_t k = 0; same && k < line.record.open_loop.size(); ++k) {
      same = line.record.open_loop[k].perturbation_rc == settings.open_loop_perturbations_rc[k] &&
             line.record.open_loop[k].replays == settings.open_loop_replays;
    }
    if (!same) {
      throw UserError(where + " was replayed open-loop with other --replays or --open-loop settings; use the same to "
                      "resume, or another output file");
    }
  }
  if (line.record.instance != instance) {
    throw UserError(where + " holds another instance under this key (written by another version of the "
                    "instance generators?); use another output file");
  }
}

}  // namespace

Shard parse_shard(std::string_view text, std::string_view what) {
  const std::size_t slash = text.find('/');
  const auto index = slash == std::string_view::npos ? std::nullopt : parse_int(text.substr(0, slash));
  const auto count = slash == std::string_view::npos ? std::nullopt : parse_int(text.substr(slash + 1));
  if (!index || !count || *count < 1 || *index < 0 || *index >= *count) {
    throw UserError(std::string(what) + " must be I/N with 0 <= I < N, not \"" + std::string(text) + "\"");
  }
  return {*index, *count};
}

std::optional<Shard> shard_from_slurm(const EnvironmentLookup& environment) {
  if (!environment("SLURM_ARRAY_TASK_ID")) return std::nullopt;
  const int id = slurm_int(environment, "SLURM_ARRAY_TASK_ID");
  Shard shard;
  std::string source;
  if (environment("SLURM_ARRAY_TASK_COUNT")) {
    shard = {id, slurm_int(environment, "SLURM_ARRAY_TASK_COUNT")};
    source = "SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT";
  } else if (environment("SLURM_ARRAY_TASK_MIN") && environment("SLURM_ARRAY_TASK_MAX")) {
    const int min = slurm_int(environment, "SLURM_ARRAY_TASK_MIN");
    const int max = slurm_int(environment, "SLURM_ARRAY_TASK_MAX");
    shard = {id - min, max - min + 1};
    source = "SLURM_ARRAY_TASK_ID within SLURM_ARRAY_TASK_MIN..SLURM_ARRAY_TASK_MAX";
  } else {
    throw UserError("SLURM_ARRAY_TASK_ID is set without SLURM_ARRAY_TASK_COUNT or SLURM_ARRAY_TASK_MIN/MAX; "
                    "give --shard I/N");
  }
  return parse_shard(std::to_string(shard.index) + "/" + std::to_string(shard.count), source);
}

std::vector<Instance> shard_instances(const std::vector<Instance>& instances, Shard shard) {
  std::vector<Instance> mine;
  for (std::size_t i = static_cast<std::size_t>(shard.index); i < instances.size(); i += static_cast<std::size_t>(shard.count)) {
    mine.push_back(instances[i]);
  }
  return mine;
}

ExperimentRecord plan_instance(const Instance& instance, const PlanningSettings& settings) {
  const InstanceFeatures features = instance_features(instance.target.shape, instance.start,
                                                     settings.sim.magnet.critical_distance, settings.sim.connection);
  GlobalPlannerOptions options;
  options.strategy = instance.strategy;
  options.timeout_s = settings.timeout_s;
  options.local = settings.local;
  options.robustness = settings.robustness;
  options.jobs = settings.lookahead_jobs;
  options.effort = settings.effort;
  const GlobalPlan plan = plan_global(instance.start, instance.target.shape, options, settings.sim);
  // Whether the start is a node comes from the planner's graph, built within the time limit.
  ExperimentRecord record = make_record(instance, settings.timeout_s, features, plan.start_in_graph, plan);
  if (!plan.success) return record;
  const Polyomino& target = instance.target.shape;
  const PlanReplay truth = replay_segments(instance.start, plan_segments(plan), settings.sim);
  record.replay = PlanTruth{truth.exact(), shapes_of(find_structures(truth.final_state, settings.sim.connection)).contains(target)};
  for (std::size_t k = 0; k < settings.open_loop_perturbations_rc.size(); ++k) {
    const double rc = settings.open_loop_perturbations_rc[k];
    const RobustnessCheck check =
        check_robustness(instance.start, plan.motions, target, rc * instance.start.cube_radius, settings.open_loop_replays,
                         instance.perturbation_seed + k, settings.sim, settings.lookahead_jobs);
    record.open_loop.push_back({rc, check.replays, check.assembled});
  }
  return record;
}

RunSummary run_experiment(const std::vector<Instance>& instances, const std::filesystem::path& output,
                          const RunOptions& options) {
  if (options.jobs < 1) throw UserError("the number of jobs must be at least 1");
  ResultsWriter writer(output);
  const ResultsContents& existing = writer.existing();
  const auto done = by_key(existing);
  std::vector<const Instance*> todo;
  RunSummary summary;
  summary.dropped_line = existing.incomplete_line;
  summary.progress.total = instances.size();
  for (const Instance& instance : instances) {
    const auto found = done.find(instance.key());
    if (found == done.end()) {
      todo.push_back(&instance);
      continue;
    }
    check_consistent(*found->second, instance, options.planning, output);
    ++summary.progress.already_done;
  }

  PlanningSettings settings = options.planning;
  // Several instances at once each get one thread: their own look-ahead and variants would
  // only compete for the same cores.
  settings.local.parallel = settings.local.parallel && options.jobs == 1;
  if (options.jobs > 1) settings.lookahead_jobs = 1;
  const auto began = Clock::now();
  std::mutex mutex;  // guards writer, summary and the progress callback
  const auto report = [&] {
    summary.progress.elapsed_s = std::chrono::duration<double>(Clock::now() - began).count();
    if (options.on_progress) options.on_progress(summary.progress);
  };
  report();
  fork_join(todo.size(), options.jobs, [&](std::size_t i) {
    const ExperimentRecord record = plan_instance(*todo[i], settings);
    const std::lock_guard lock(mutex);
    writer.append(record);
    ++summary.progress.planned;
    summary.progress.successes += record.success;
    report();
  });
  return summary;
}

}  // namespace mmc::planner
