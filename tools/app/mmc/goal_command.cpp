// mmc goal --lab LAB.json TARGET.json: the operator's goal for a running mmcd, signed with the
// lab's key (docs/security.md).

#include <iostream>

#include <lcm/lcm-cpp.hpp>
#include <mmc/goal_t.hpp>

#include "core/error.hpp"
#include "core/json_io.hpp"
#include "planner/connection_options.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/lab/config/lab_config.hpp"
#include "tools/lab/lcm_bridge/convert.hpp"
#include "tools/lab/lcm_bridge/message_auth.hpp"
#include "tools/app/mmc/commands.hpp"

namespace mmc::tools {

int run_goal(const Args& args) {
  cli::ArgParser p("mmc goal", "Ask the lab's running mmcd to assemble a target: publishes a goal_t on MMC_GOAL, "
                               "authenticated with the lab's auth_key.");
  p.add_positional("target", "TARGET.json, the polyomino to assemble");
  p.add_required_option("--lab", "LAB.json", "the lab configuration: its LCM URL and auth_key");
  p.add_option("--strategy", "S", "min-dist, grow-largest or grow-smallest (default: the lab's)");
  p.add_option("--timeout", "S", "planning time limit, seconds (default: the lab's)");
  if (!p.parse(args, std::cout)) return cli::kExitOk;
  const lab::LabConfig lab = lab::read_lab_config(p.get("--lab"));
  if (!lab.auth_key_file) {
    throw UserError(p.get("--lab") + ": the lab has no auth_key: mmcd makes a key per run, so its goal comes only "
                    "from mmcd --goal");
  }
  const lcm_bridge::AuthKey key = lcm_bridge::AuthKey::read(*lab.auth_key_file);
  const Target target = read_target_file(p.positional("target"));
  // The time as seq: larger than any earlier goal's, so mmcd's replay window takes it.
  const std::int64_t now = lcm_bridge::wall_utime();
  goal_t goal = lcm_bridge::to_lcm(target, {now, now});
  if (p.has("--strategy")) {
    if (!planner::parse_strategy(p.get("--strategy"))) throw cli::UsageError("mmc goal: unknown --strategy " + p.get("--strategy"));
    goal.strategy = p.get("--strategy");
  }
  if (p.has("--timeout")) {
    goal.timeout_s = p.get_double("--timeout");
    if (!(goal.timeout_s >= 0.1 && goal.timeout_s <= 86400.0)) throw cli::UsageError("mmc goal: --timeout must be 0.1 s to a day");
  }
  lcm_bridge::sign(goal, key);
  lcm::LCM lcm(lab.lcm_url);
  if (!lcm.good()) throw UserError("mmc goal: cannot open LCM at \"" + lab.lcm_url + "\"");
  if (lcm.publish("MMC_GOAL", &goal) != 0) throw UserError("mmc goal: cannot publish on " + lab.lcm_url);
  std::cout << "mmc goal: \"" << target.name << "\" (" << target.shape.cells().size() << " cubes) sent on MMC_GOAL\n";
  return cli::kExitOk;
}

}  // namespace mmc::tools
