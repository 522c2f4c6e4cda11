// The search planner against Align–Walk–Realign on hand-made problems: never worse, the same
// with any number of threads, and its plans are what their motions do.

#include "planner/local_search.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"
#include "tests/support/shapes.hpp"

namespace mmc::planner {
namespace {

using testing::shape_from_rows;

Configuration scene(const std::vector<std::pair<Polyomino, Vec2>>& parts) {
  return testing::scene_of(parts, 50, 50, 0.0005);
}

struct Problem {
  Configuration start;
  LocalRequest request;
};

std::vector<Problem> problems() {
  const Polyomino red = Polyomino::single(CubeType::kRed);
  const Polyomino blue = Polyomino::single(CubeType::kBlue);
  return {{scene({{red, {20, 25}}, {blue, {30, 25}}}), {0, Face::kEast, 1, Face::kWest}},
          {scene({{red, {18, 30}}, {blue, {28, 22}}}), {0, Face::kNorth, 1, Face::kSouth}},
          {scene({{shape_from_rows({"R.", "BR"}), {14, 20}}, {blue, {30, 26}}}), {2, Face::kEast, 3, Face::kWest}}};
}

LocalPlannerOptions search_options(LocalObjective objective, bool parallel) {
  LocalPlannerOptions o;
  o.planner = LocalPlannerKind::kSearch;
  o.objective = objective;
  o.parallel = parallel;
  return o;
}

TEST(LocalSearch, IsNeverWorseThanAlignWalkRealignAndBeatsItOnTheReferenceJoin) {
  for (const LocalObjective objective : {LocalObjective::kCost, LocalObjective::kSteps}) {
    const std::vector<Problem> all = problems();
    for (std::size_t k = 0; k < all.size(); ++k) {
      LocalPlannerOptions awr_options;
      awr_options.objective = objective;
      const LocalPlan awr = plan_local(all[k].start, all[k].request, awr_options);
      const LocalPlan search = plan_local(all[k].start, all[k].request, search_options(objective, true));
      ASSERT_TRUE(awr.success()) << k;
      ASSERT_TRUE(search.success()) << k;
      EXPECT_FALSE(better_plan(awr, search, objective)) << k;
      EXPECT_GT(search.stats.openings, 0) << k;
      if (k == 0 && objective == LocalObjective::kCost) {
        EXPECT_LT(search.cost, awr.cost);
      }
    }
  }
}

TEST(LocalPlanner, MinimisingStepsWalksAtTheStepsAnglesInFewerStepsForAboutTheSameCost) {
  const Problem reference = problems()[0];
  LocalPlannerOptions by_steps;
  by_steps.objective = LocalObjective::kSteps;
  const LocalPlan cheap = plan_local(reference.start, reference.request, LocalPlannerOptions{});
  const LocalPlan short_plan = plan_local(reference.start, reference.request, by_steps);
  ASSERT_TRUE(cheap.success());
  ASSERT_TRUE(short_plan.success());
  for (const Motion& m : short_plan.motions) {
    if (const auto* walk = std::get_if<PivotWalk>(&m)) {
      const double alpha = std::abs(walk->alpha);
      EXPECT_TRUE(alpha == by_steps.steps_alpha_far || alpha == by_steps.steps_alpha_near) << alpha;
    }
  }
  // Cycles at 60° walk half as far again as at 40°, for 2.5 % more cost per distance.
  EXPECT_LT(count_steps(short_plan.motions).total(), 0.75 * count_steps(cheap.motions).total());
  EXPECT_LT(short_plan.cost, 1.1 * cheap.cost);
}

TEST(LocalSearch, GivesTheSamePlanOnOneThreadAndOnMany) {
  // Under either objective variants are cut short by whichever success finished first.
  for (const LocalObjective objective : {LocalObjective::kCost, LocalObjective::kSteps}) {
    for (const Problem& p : problems()) {
      const LocalPlan one = plan_local(p.start, p.request, search_options(objective, false));
      const LocalPlan many = plan_local(p.start, p.request, search_options(objective, true));
      EXPECT_EQ(many.outcome, one.outcome);
      EXPECT_EQ(many.motions, one.motions);
      EXPECT_EQ(many.final_state, one.final_state);
      EXPECT_EQ(many.stats.sim_steps, one.stats.sim_steps);  // the total depends on which variant finished first
    }
  }
}

TEST(LocalSearch, ItsMotionsPlayedFromTheStartEndInItsFinalState) {
  for (const Problem& p : problems()) {
    const LocalPlan plan = plan_local(p.start, p.request, search_options(LocalObjective::kCost, true));
    sim::Simulator sim(p.start);
    ASSERT_TRUE(sim::replay(sim, plan.motions));
    EXPECT_EQ(sim.snapshot(), plan.final_state);
    EXPECT_NEAR(plan.cost, total_cost(plan.motions), 1e-12);
  }
}

}  // namespace
}  // namespace mmc::planner
