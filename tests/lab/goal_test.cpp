// Goals from the bus (tools/lab/daemon/goal.hpp): what a goal_t may ask for, and the clear refusal
// of what it may not.

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "core/json_io.hpp"
#include "tests/support/user_error.hpp"
#include "tools/lab/lcm_bridge/convert.hpp"
#include "tools/lab/daemon/goal.hpp"

namespace mmc::mmcd {
namespace {

goal_t domino() {
  const Target target = read_target_file(std::string(MMC_SOURCE_DIR) + "/tools/examples/targets/domino.json");
  return lcm_bridge::to_lcm(target, {0, 7});
}

TEST(Goal, TimeLimitIsTheLabsOrAUsableTime) {
  const lab::PlannerSettings lab;
  goal_t m = domino();
  m.timeout_s = 0.0;
  EXPECT_EQ(goal_from_lcm(m, lab).planner.timeout_s, lab.timeout_s);
  m.timeout_s = 30.0;
  EXPECT_EQ(goal_from_lcm(m, lab).planner.timeout_s, 30.0);
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(), -1.0, 1e-300, 1e308}) {
    m.timeout_s = bad;
    EXPECT_NE(testing::user_error_of([&] { goal_from_lcm(m, lab); }).find("MMC_GOAL 7: timeout_s"), std::string::npos)
        << bad;
  }
}

TEST(Goal, TextFromTheBusIsPrintableInErrorsAndNames) {
  const lab::PlannerSettings lab;
  goal_t m = domino();
  m.strategy = std::string("\x1b[2Jbad\0x", 9);
  EXPECT_EQ(testing::user_error_of([&] { goal_from_lcm(m, lab); }), "MMC_GOAL 7: unknown strategy \"?[2Jbad?x\"");
  m = domino();
  m.name = "line\nbreak";
  EXPECT_EQ(goal_from_lcm(m, lab).target.name, "line?break");
}

TEST(Goal, RepeatedOrDisconnectedCellsAreRefused) {
  const lab::PlannerSettings lab;
  goal_t m = domino();
  m.cells[1] = m.cells[0];
  EXPECT_EQ(testing::user_error_of([&] { goal_from_lcm(m, lab); }), "MMC_GOAL 7: two cells of the target share a position");
  m = domino();
  m.cells[1].x += 2;
  EXPECT_EQ(testing::user_error_of([&] { goal_from_lcm(m, lab); }), "MMC_GOAL 7: the target is empty or not connected");
}

}  // namespace
}  // namespace mmc::mmcd
