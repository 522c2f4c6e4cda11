#include "tools/lab/daemon/plan_message.hpp"

namespace mmc::mmcd {

plan_t to_lcm(const PlanReport& report, lcm_bridge::Stamp stamp) {
  const planner::GlobalPlan& p = report.plan;
  plan_t m;
  m.utime = stamp.utime;
  m.seq = stamp.seq;
  m.goal_seq = report.goal_seq;
  m.state_seq = report.state_seq;
  m.success = p.success;
  m.failure = p.failure;
  m.cost = p.cost;
  m.planning_time_s = p.planning_time_s;
  m.n_local = p.n_local;
  m.n_config = p.n_config;
  for (const Motion& motion : p.motions) m.motions.push_back(lcm_bridge::to_lcm(motion));
  m.num_motions = static_cast<std::int32_t>(m.motions.size());
  return m;
}

}  // namespace mmc::mmcd
