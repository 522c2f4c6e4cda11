#pragma once
// The planner of a recorded lab run, run again: every plan mmcd published (MMC_PLAN) is planned
// anew from what it was planned from, and compared with the recorded one — so a lab can check a
// new planner version or setting against the runs it made before (`mmc replay --rerun planner`).
//
// What a plan was planned from, as the log holds it: the tracked state it names (MMC_STATE with
// its state_seq, cubes at rest as mmcd takes them), the field mmcd held meanwhile (the last
// MMC_FIELD_CMD before the plan, in the plane), the goal (MMC_GOAL with its goal_seq, or the
// run's command-line goal for goal_seq −1), and the lab's planner settings and model. The
// strategy is the goal's, except for mmcd's retries after a failed plan from the same state,
// which take the other strategies in turn: a plan's attempt is the number of failed plans for
// the same goal and state right before it.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/configuration.hpp"
#include "core/json_io.hpp"
#include "core/motion.hpp"
#include "tools/lab/config/lab_config.hpp"
#include "tools/lab/daemon/goal.hpp"

namespace mmc::rerun {

/// A plan as recorded, with what it was planned from.
struct RecordedPlan {
  std::int64_t seq = 0;  // of its MMC_PLAN message
  std::int64_t goal_seq = -1;
  std::int64_t state_seq = -1;
  int attempt = 0;  // 0: the goal's strategy; k: mmcd's k-th retry from the same state
  mmcd::Goal goal;
  Configuration start;
  bool success = false;
  std::string failure;
  double cost = 0.0;  // rad
  double planning_time_s = 0.0;
  std::vector<Motion> motions;
};

struct RecordedPlans {
  std::vector<RecordedPlan> plans;
  /// Plans that cannot be planned again, each with why (its state or goal is not in the log).
  std::vector<std::string> skipped;
};

/// The plans of `log`, a run of the lab `lab`; `command_line_goal` is the target of plans for
/// mmcd's --goal (goal_seq −1), which the log does not hold. Throws UserError naming the log
/// when it is not one.
RecordedPlans recorded_plans(const std::filesystem::path& log, const lab::LabConfig& lab,
                             const std::optional<Target>& command_line_goal);

/// A recorded plan against the same planning done again.
struct PlanComparison {
  std::int64_t seq = 0;
  std::string strategy;
  bool recorded_success = false;
  bool rerun_success = false;
  std::string recorded_failure;
  std::string rerun_failure;
  double recorded_cost = 0.0;  // rad
  double rerun_cost = 0.0;
  int recorded_motions = 0;
  int rerun_motions = 0;
  /// Index of the first motion that differs (either list ending counts); −1 when all are equal.
  int first_difference = -1;
  double recorded_planning_s = 0.0;
  double rerun_planning_s = 0.0;  // wall

  /// Same success and the same motions, bit for bit.
  bool same() const { return recorded_success == rerun_success && first_difference < 0; }
};

/// Plans `recorded` again with `lab`'s model and the goal's planner settings (mmcd's, as the
/// goal carries them), on the calling thread and the settings' jobs.
PlanComparison rerun_plan(const RecordedPlan& recorded, const lab::LabConfig& lab);

/// {"seq", "same", "strategy", "recorded": {...}, "rerun": {...}, "first_difference"}.
nlohmann::json to_json(const PlanComparison& comparison);

}  // namespace mmc::rerun
