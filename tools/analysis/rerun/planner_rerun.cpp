#include "tools/analysis/rerun/planner_rerun.hpp"

#include <map>

#include <mmc/field_cmd_t.hpp>
#include <mmc/goal_t.hpp>
#include <mmc/plan_t.hpp>
#include <mmc/workspace_state_t.hpp>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "planner/global_planner.hpp"
#include "tools/lab/daemon/plan_executor.hpp"
#include "tools/lab/daemon/plan_message.hpp"
#include "tools/lab/daemon/tracked_state.hpp"
#include "tools/lab/lcm_bridge/convert.hpp"
#include "tools/lab/lcm_log/event_log.hpp"

namespace mmc::rerun {
namespace {

std::vector<Motion> motions_of(const plan_t& m) {
  std::vector<Motion> motions;
  for (const motion_t& motion : m.motions) motions.push_back(lcm_bridge::motion_from_lcm(motion));
  return motions;
}

}  // namespace

RecordedPlans recorded_plans(const std::filesystem::path& log, const lab::LabConfig& lab,
                             const std::optional<Target>& command_line_goal) {
  lcm_log::EventLogReader reader(log);
  const std::size_t lab_cubes = lab.cube_types().size();
  std::map<std::int64_t, mmcd::TrackedState> states;
  std::map<std::int64_t, goal_t> goals;
  std::optional<double> held_azimuth;
  RecordedPlans out;
  while (const std::optional<lcm_log::LogEvent> e = reader.next()) {
    if (e->channel == "MMC_STATE") {
      const auto state = lcm_log::convert_event<workspace_state_t>(
          *e, [&](const workspace_state_t& m) { return std::pair{m.seq, mmcd::tracked_state(m, lab_cubes)}; });
      if (state) states.insert_or_assign(state->first, state->second);
    } else if (e->channel == "MMC_GOAL") {
      if (const auto m = lcm_log::decode_event<goal_t>(*e)) goals[m->seq] = *m;
    } else if (e->channel == "MMC_FIELD_CMD") {
      if (const auto m = lcm_log::decode_event<field_cmd_t>(*e)) held_azimuth = m->azimuth;
    } else if (e->channel == "MMC_PLAN") {
      const auto m = lcm_log::decode_event<plan_t>(*e);
      if (!m) continue;
      const std::string name = "plan " + std::to_string(m->seq);
      const auto state = states.find(m->state_seq);
      if (state == states.end() || !state->second.complete) {
        out.skipped.push_back(name + ": its state " + std::to_string(m->state_seq) + " is not in the log (or not every cube)");
        continue;
      }
      RecordedPlan plan;
      if (m->goal_seq < 0) {
        if (!command_line_goal) {
          out.skipped.push_back(name + ": planned for mmcd's --goal, and no goal was given for it");
          continue;
        }
        plan.goal = {*command_line_goal, {}, -1, lab.planner};
      } else {
        const auto goal = goals.find(m->goal_seq);
        if (goal == goals.end()) {
          out.skipped.push_back(name + ": its goal " + std::to_string(m->goal_seq) + " is not in the log");
          continue;
        }
        try {
          plan.goal = mmcd::goal_from_lcm(goal->second, lab.planner);
        } catch (const UserError& error) {
          out.skipped.push_back(name + ": " + error.what());
          continue;
        }
      }
      plan.seq = m->seq;
      plan.goal_seq = m->goal_seq;
      plan.state_seq = m->state_seq;
      const RecordedPlan* before = out.plans.empty() ? nullptr : &out.plans.back();
      if (before && !before->success && before->goal_seq == plan.goal_seq && before->state_seq == plan.state_seq) {
        plan.attempt = before->attempt + 1;
      }
      plan.start = state->second.config;
      plan.start.field = {held_azimuth.value_or(plan.start.field.azimuth), Elevation::kNeutral};
      for (CubeState& c : plan.start.cubes) c.velocity.reset();
      plan.success = m->success;
      plan.failure = m->failure;
      plan.cost = m->cost;
      plan.planning_time_s = m->planning_time_s;
      plan.motions = motions_of(*m);
      out.plans.push_back(std::move(plan));
    }
  }
  return out;
}

PlanComparison rerun_plan(const RecordedPlan& recorded, const lab::LabConfig& lab) {
  planner::GlobalPlannerOptions options;
  options.strategy = mmcd::strategy_of_attempt(recorded.goal.planner.strategy, recorded.attempt);
  options.timeout_s = recorded.goal.planner.timeout_s;
  options.jobs = recorded.goal.planner.jobs;
  options.local = recorded.goal.planner.local;
  planner::GlobalPlan plan = planner::plan_global(recorded.start, recorded.goal.target.shape, options, lab.sim_params);
  PlanComparison c;
  c.seq = recorded.seq;
  c.strategy = planner::to_string(options.strategy);
  c.recorded_failure = recorded.failure;
  c.rerun_failure = plan.failure;
  c.rerun_planning_s = plan.planning_time_s;
  // Through the message, so both lists are what mmcd would have published.
  const plan_t again = mmcd::to_lcm({std::move(plan), recorded.goal_seq, recorded.state_seq}, {});
  const std::vector<Motion> motions = motions_of(again);
  c.recorded_success = recorded.success;
  c.rerun_success = again.success;
  c.recorded_cost = recorded.cost;
  c.rerun_cost = again.cost;
  c.recorded_motions = static_cast<int>(recorded.motions.size());
  c.rerun_motions = static_cast<int>(motions.size());
  c.recorded_planning_s = recorded.planning_time_s;
  for (std::size_t k = 0; k < std::max(motions.size(), recorded.motions.size()); ++k) {
    if (k >= motions.size() || k >= recorded.motions.size() || !(motions[k] == recorded.motions[k])) {
      c.first_difference = static_cast<int>(k);
      break;
    }
  }
  return c;
}

nlohmann::json to_json(const PlanComparison& c) {
  const auto side = [](bool success, const std::string& failure, double cost, int motions, double planning_s) {
    return nlohmann::json{{"success", success}, {"failure", failure}, {"cost", cost}, {"motions", motions}, {"planning_time_s", planning_s}};
  };
  return {{"seq", c.seq},
          {"same", c.same()},
          {"strategy", c.strategy},
          {"recorded", side(c.recorded_success, c.recorded_failure, c.recorded_cost, c.recorded_motions, c.recorded_planning_s)},
          {"rerun", side(c.rerun_success, c.rerun_failure, c.rerun_cost, c.rerun_motions, c.rerun_planning_s)},
          {"first_difference", c.first_difference < 0 ? nlohmann::json() : nlohmann::json(c.first_difference)}};
}

}  // namespace mmc::rerun
