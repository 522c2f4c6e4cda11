#pragma once
// The MMC_PLAN message of a finished plan.

#include <mmc/plan_t.hpp>

#include "tools/lab/lcm_bridge/convert.hpp"
#include "tools/lab/daemon/plan_executor.hpp"

namespace mmc::mmcd {

/// Every motion of the plan (its settling wait, then each step's), with its statistics.
plan_t to_lcm(const PlanReport& report, lcm_bridge::Stamp stamp);

}  // namespace mmc::mmcd
