// Robustness of open-loop plans: replays from perturbed starts, and the global planner keeping
// only local plans that survive them.

#include "planner/plan_robustness.hpp"

#include <gtest/gtest.h>

#include "planner/global_planner.hpp"
#include "planner/instance_generators.hpp"
#include "tests/support/shapes.hpp"

namespace mmc::planner {
namespace {

using testing::shape_from_rows;

constexpr double kR = 0.0005;

Configuration scattered(const Polyomino& target, std::uint64_t seed) {
  RandomConfigurationOptions o;
  o.workspace = {40 * kR, 40 * kR};
  o.cube_radius = kR;
  o.allow_contacts = false;
  return random_configuration(target, o, seed);
}

TEST(PlanRobustness, CountsTheReplaysThatStillAssembleTheTarget) {
  const Polyomino target = shape_from_rows({"R", "B", "R"});
  const Configuration start = scattered(target, 3);
  const GlobalPlan plan = plan_global(start, target);
  ASSERT_TRUE(plan.success) << plan.failure;
  // Unmoved starts replay the plan exactly: every one assembles.
  const RobustnessCheck exact = check_robustness(start, plan.motions, target, 0.0, 3, 1);
  EXPECT_EQ(exact.assembled, 3);
  EXPECT_EQ(exact.fraction(), 1.0);
  // A target the plan does not make is never assembled.
  EXPECT_EQ(check_robustness(start, plan.motions, shape_from_rows({"RBR"}), 0.0, 3, 1).assembled, 0);
  // Moved starts: the same count on one thread or two.
  const RobustnessCheck one = check_robustness(start, plan.motions, target, 0.2 * kR, 6, 9, {}, 1);
  const RobustnessCheck two = check_robustness(start, plan.motions, target, 0.2 * kR, 6, 9, {}, 2);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one.replays, 6);
  EXPECT_EQ(one.perturbation, 0.2 * kR);
}

TEST(GlobalPlanner, PrefersLocalPlansThatSurvivePerturbedStarts) {
  const Polyomino target = shape_from_rows({"RB"});
  const Configuration start = scattered(target, 5);
  GlobalPlannerOptions unchecked;
  unchecked.robustness.replays = 0;
  const GlobalPlan trusting = plan_global(start, target, unchecked);
  ASSERT_TRUE(trusting.success) << trusting.failure;
  EXPECT_FALSE(trusting.local_outcomes.contains("fragile"));
  EXPECT_TRUE(trusting.robust);
  // Starts moved by up to 4 r_C: no plan for the nominal start survives them, so every local
  // plan is fragile; with no robust plan at all the search runs again without the check and
  // finds the plan it would have made without it, marked as not robust.
  GlobalPlannerOptions strict;
  strict.robustness = {3, 4.0};
  const GlobalPlan fallback = plan_global(start, target, strict);
  EXPECT_TRUE(fallback.success) << fallback.failure;
  EXPECT_FALSE(fallback.robust);
  ASSERT_TRUE(fallback.local_outcomes.contains("fragile"));
  EXPECT_GE(fallback.local_outcomes.at("fragile"), 1);
  EXPECT_EQ(fallback.motions, trusting.motions);
  EXPECT_GT(fallback.n_local, trusting.n_local);  // both searches counted
  // The default check keeps this easy join.
  const GlobalPlan checked = plan_global(start, target);
  EXPECT_TRUE(checked.success) << checked.failure;
  EXPECT_TRUE(checked.robust);
}

}  // namespace
}  // namespace mmc::planner
