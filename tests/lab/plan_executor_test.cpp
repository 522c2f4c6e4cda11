// The daemon's executor (tools/lab/daemon/plan_executor.hpp), fed tracked states by hand: a plan is
// dropped when the table moved while it was made, but not forever — after kStaleInARow in a row
// the next is kept, and its first join checked from where the table is.

#include "tools/lab/daemon/plan_executor.hpp"

#include <chrono>
#include <sstream>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/structures.hpp"
#include "tests/lab/test_lab.hpp"
#include "tests/support/shapes.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/lab/lcm_bridge/convert.hpp"

namespace mmc::mmcd {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// A red cube and a blue one 10 r_C apart, both shifted by `shift` r_C along x.
Configuration two_cubes(const lab::LabConfig& lab, double shift) {
  Configuration c;
  c.workspace = lab.workspace();
  c.cube_radius = lab.cube_radius();
  const double r = c.cube_radius;
  for (const auto& [type, x] : {std::pair{CubeType::kRed, 15.0}, std::pair{CubeType::kBlue, 25.0}}) {
    const auto cubes = testing::place_shape(Polyomino::single(type), {Vec2{x + shift, 20.0} * r, 0.0}, r);
    c.cubes.insert(c.cubes.end(), cubes.begin(), cubes.end());
  }
  return c;
}

class Table {
 public:
  Table(PlanExecutor& executor, const lab::LabConfig& lab) : executor_(executor), lab_(lab) {}
  /// One tracked state of `c`, every cube seen.
  void show(const Configuration& c) {
    ++seq_;
    executor_.on_state(lcm_bridge::to_lcm(c, find_structures(c, lab_.sim_params.connection), {seq_ * 100000, seq_}));
  }
  /// As many states of `c` as make a stable run.
  void keep_still(const Configuration& c) {
    for (int i = 0; i < lab_.executor.stable_states; ++i) show(c);
  }

 private:
  PlanExecutor& executor_;
  const lab::LabConfig& lab_;
  std::int64_t seq_ = 0;
};

// Ticks until the plan in flight is taken (readiness, not time: the deadline only ends a hang).
void take_plan(PlanExecutor& executor) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (executor.take_plans().empty()) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline) << executor.status();
    executor.tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

TEST(PlanExecutor, APlanStaleTooOftenIsKeptAndItsJoinCheckedFromTheTable) {
  ::mmc::testing::TempDir dir;
  const lab::LabConfig lab = lab::read_lab_config(::mmc::testing::write_test_lab(dir.path(), {}));
  std::ostringstream log;
  PlanExecutor executor(lab, log);
  Goal goal;
  goal.target = {testing::shape_from_rows({"RB"}), "domino"};
  goal.planner = lab.planner;
  executor.set_goal(goal);
  Table table(executor, lab);
  const Configuration here = two_cubes(lab, 0.0);
  const Configuration there = two_cubes(lab, 0.5);  // 0.5 r_C: more than twice the stable distance
  table.keep_still(here);  // the cubes are seen
  // Each plan is made from one place while the table shows the other once it is under way.
  for (int plan = 1; plan <= kStaleInARow + 1; ++plan) {
    const bool odd = plan % 2 == 1;
    table.keep_still(odd ? here : there);
    ASSERT_THAT(executor.status(), StartsWith("planning (plan " + std::to_string(plan) + ")")) << log.str();
    table.show(odd ? there : here);
    take_plan(executor);
    EXPECT_EQ(executor.result().stale_plans, plan);
    EXPECT_THAT(executor.status(), StartsWith(plan <= kStaleInARow ? "settling before planning" : "checking before "))
        << log.str();
  }
  EXPECT_THAT(log.str(), HasSubstr("3 times in a row, its structures did not: going on from the tracked state"));
  // The kept plan's join is checked from the next stable state, and streamed: no further plan.
  table.keep_still((kStaleInARow + 1) % 2 == 1 ? there : here);  // where the last plan left it
  EXPECT_THAT(executor.status(), HasSubstr("from the tracked state")) << log.str();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
  while (executor.status().starts_with("checking")) {
    ASSERT_LT(std::chrono::steady_clock::now(), deadline);
    executor.tick();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_THAT(executor.status(), StartsWith("executing ")) << log.str();
  EXPECT_EQ(executor.result().plans, kStaleInARow + 1);
  EXPECT_EQ(executor.result().stale_plans, kStaleInARow + 1);
}

}  // namespace
}  // namespace mmc::mmcd
