#include "tools/analysis/hil/hil_runner.hpp"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <mutex>
#include <set>

#include "core/version.hpp"
#include "core/error.hpp"
#include "core/file_format.hpp"
#include "core/json_lines.hpp"
#include "planner/fork_join.hpp"
#include "tools/lab/lcm_log/log_summary.hpp"
#include "tools/lab/process/child_process.hpp"

namespace mmc::hil {
namespace {

constexpr const char* kWhat = "a hardware-in-the-loop results file";

std::string folder_of(const std::string& key) {
  std::string name = key;
  std::replace(name.begin(), name.end(), '/', '_');
  std::replace(name.begin(), name.end(), '=', '-');
  return name;
}

}  // namespace

HilRecord run_hil_instance(const HilInstance& instance, const HilSettings& settings) {
  const std::filesystem::path dir = settings.work_dir / folder_of(instance.key());
  std::filesystem::remove_all(dir);
  const std::filesystem::path lab = write_instance_lab(instance, dir);
  const std::filesystem::path goal = dir / "target.json";
  write_json_document(goal, formats::kTarget, to_json(instance.target));
  const std::filesystem::path run = dir / "run";
  HilRecord r;
  r.instance = instance;
  r.mmc_version = mmc_version();  // mmcd is of the same build (beside this program)
  r.timeout_s = settings.timeout_s;
  const auto began = std::chrono::steady_clock::now();
  {
    process::SpawnOptions options;
    options.log_file = dir / "mmcd.log";
    options.parent_death_signal = SIGTERM;
    process::ChildProcess mmcd({settings.mmcd.string(), "--config", lab.string(), "--goal", goal.string(),
                                "--exit-when-done", "--timeout", std::to_string(settings.timeout_s), "--private-network",
                                "--record", run.string()},
                               options);
    // mmcd ends itself at its time limit; the margin covers stopping its nodes.
    r.exit_code = mmcd.stop(0, settings.timeout_s + 120.0);
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  std::string believed_failure;
  if (std::filesystem::exists(run / "result.json")) {
    const nlohmann::json result = read_json_document(run / "result.json", {formats::kResult});
    r.believed_assembled = result.value("assembled", false);
    r.plans = result.value("plans", 0);
    r.replans = result.value("replans", 0);
    r.local_replans = result.value("local_replans", 0);
    r.separations = result.value("separations", 0);
    r.stale_plans = result.value("stale_plans", 0);
    r.lab_time_s = result.value("goal_lab_time_s", 0.0);
    r.interrupted = result.value("stopped_by_signal", 0) != 0;
    if (result.contains("failure") && result["failure"].is_string()) believed_failure = result["failure"].get<std::string>();
    if (result.value("timed_out", false)) believed_failure = "mmcd's time limit";
    if (const std::string node = result.value("node_failure", std::string()); !node.empty()) believed_failure = "a node failed: " + node;
  }
  if (std::filesystem::exists(run / "lab.lcm")) {
    const lcm_log::LogSummary log = lcm_log::summarize_log(run / "lab.lcm");
    r.messages = log.events;
    if (log.last_truth) {
      r.truth_structures = log.last_truth->to_string();
      r.assembled = log.last_truth->contains(instance.target.shape);
    }
  }
  // Killed outright, mmcd writes no result; its exit code is then 128 + the signal.
  if (!std::filesystem::exists(run / "result.json") && r.exit_code > 128) r.interrupted = true;
  if (!r.assembled) {
    if (!believed_failure.empty()) {
      r.failure = believed_failure;
    } else if (r.believed_assembled) {
      r.failure = "the true table does not hold the target";
    } else {
      r.failure = "mmcd exited with code " + std::to_string(r.exit_code) + " (see " + (dir / "mmcd.log").string() + ")";
    }
  }
  if (!settings.keep_runs && r.assembled) std::filesystem::remove_all(dir);
  return r;
}

std::vector<HilRecord> read_hil_results(const std::filesystem::path& path) {
  std::vector<HilRecord> records;
  for (const JsonLine& l : read_json_lines(path, kWhat).lines) {
    records.push_back(hil_record_from_json(JsonReader(l.value, path.string() + ":" + std::to_string(l.line))));
  }
  return records;
}

HilProgress run_hil(const std::vector<HilInstance>& instances, const std::filesystem::path& output, int jobs,
                    const HilSettings& settings, const std::function<void(const HilProgress&)>& on_progress) {
  JsonLinesWriter file(output, kWhat);
  std::set<std::string> done;
  for (const JsonLine& l : file.existing().lines) {
    const HilRecord r = hil_record_from_json(JsonReader(l.value, output.string() + ":" + std::to_string(l.line)));
    if (r.timeout_s != settings.timeout_s) {
      throw UserError(output.string() + ":" + std::to_string(l.line) + ": " + r.instance.key() + " ran with a time limit of " +
                      std::to_string(r.timeout_s) + " s, this run uses " + std::to_string(settings.timeout_s) +
                      " s; use the same --timeout to resume, or another output file");
    }
    done.insert(r.instance.key());
  }
  std::vector<const HilInstance*> todo;
  HilProgress progress;
  progress.total = instances.size();
  for (const HilInstance& i : instances) {
    if (done.contains(i.key())) {
      ++progress.already_done;
    } else {
      todo.push_back(&i);
    }
  }
  std::mutex mutex;  // guards the file, the progress and its callback
  if (on_progress) on_progress(progress);
  planner::fork_join(todo.size(), jobs, [&](std::size_t k) {
    const HilRecord record = run_hil_instance(*todo[k], settings);
    const std::lock_guard lock(mutex);
    if (record.interrupted) {
      ++progress.interrupted;
    } else {
      file.append(to_json(record));
      ++progress.run;
      progress.assembled += record.assembled;
    }
    if (on_progress) on_progress(progress);
  });
  return progress;
}

}  // namespace mmc::hil
