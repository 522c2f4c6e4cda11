#include "tools/lab/daemon/goal.hpp"

#include <algorithm>
#include <stdexcept>

#include "tools/lab/lcm_bridge/convert.hpp"
#include "tools/lab/lcm_bridge/printable.hpp"

namespace mmc::mmcd {
namespace {

constexpr double kMinTimeout = 0.1;    // s
constexpr double kMaxTimeout = 86400;  // s

std::string colours(std::size_t red, std::size_t blue) {
  return std::to_string(red) + " red and " + std::to_string(blue) + " blue";
}

}  // namespace

Goal goal_from_lcm(const goal_t& message, const lab::PlannerSettings& lab_planner) {
  Goal goal;
  goal.seq = message.seq;
  goal.planner = lab_planner;
  if (!message.strategy.empty()) {
    const auto strategy = planner::parse_strategy(message.strategy);
    if (!strategy) throw UserError("MMC_GOAL " + std::to_string(message.seq) + ": unknown strategy \"" + lcm_bridge::printable(message.strategy) + "\"");
    goal.planner.strategy = *strategy;
  }
  // 0 keeps the lab's planning time; anything else must be a time a planner can use.
  if (!(message.timeout_s == 0.0 || (message.timeout_s >= kMinTimeout && message.timeout_s <= kMaxTimeout))) {
    throw UserError("MMC_GOAL " + std::to_string(message.seq) + ": timeout_s " + std::to_string(message.timeout_s) +
                    " is neither 0 (the lab's) nor between 0.1 s and a day");
  }
  if (message.timeout_s > 0.0) goal.planner.timeout_s = message.timeout_s;
  try {
    goal.target = lcm_bridge::target_from_lcm(message);
    goal.target.name = lcm_bridge::printable(goal.target.name);
  } catch (const std::invalid_argument&) {
    throw UserError("MMC_GOAL " + std::to_string(message.seq) + ": two cells of the target share a position");
  }
  if (goal.target.shape.empty() || !goal.target.shape.is_connected()) {
    throw UserError("MMC_GOAL " + std::to_string(message.seq) + ": the target is empty or not connected");
  }
  return goal;
}

std::optional<std::string> goal_problem(const Polyomino& target, const std::vector<CubeType>& cubes) {
  const auto red = static_cast<std::size_t>(std::count(cubes.begin(), cubes.end(), CubeType::kRed));
  const std::size_t blue = cubes.size() - red;
  if (target.count(CubeType::kRed) == red && target.count(CubeType::kBlue) == blue) return std::nullopt;
  return "the target needs " + colours(target.count(CubeType::kRed), target.count(CubeType::kBlue)) +
         " cubes, the lab has " + colours(red, blue);
}

}  // namespace mmc::mmcd
