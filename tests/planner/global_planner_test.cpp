// The global planner on small targets. Success is checked from the simulator's own view of the
// final configuration, not from the planner's claim.

#include "planner/global_planner.hpp"

#include <gtest/gtest.h>

#include "planner/instance_generators.hpp"
#include "planner/plan_replay.hpp"
#include "planner/shape_library.hpp"
#include "planner/tcsa_graph.hpp"
#include "sim/motion_executor.hpp"
#include "sim/simulator.hpp"
#include "tests/support/shapes.hpp"

namespace mmc::planner {
namespace {

using testing::empty_workspace;
using testing::place_shape;
using testing::shape_from_rows;

constexpr double kR = 0.0005;

Configuration scattered(const Polyomino& target, std::uint64_t seed) {
  RandomConfigurationOptions o;
  o.workspace = {50 * kR, 50 * kR};
  o.cube_radius = kR;
  o.allow_contacts = false;
  return random_configuration(target, o, seed);
}

TEST(GlobalPlanner, AssemblesSmallTargetsAndTheSimulatorAgrees) {
  const std::vector<Polyomino> targets = {shape_from_rows({"RB"}), shape_from_rows({"R", "B", "R"}),
                                          shape_from_rows({"R.", "BR"}), shape_from_rows({"RB", "BR"})};
  for (const Polyomino& target : targets) {
    const Configuration start = scattered(target, 11);
    const GlobalPlan plan = plan_global(start, target);
    ASSERT_TRUE(plan.success) << target.to_ascii() << plan.failure;
    EXPECT_EQ(plan.steps.size(), target.size() - 1);
    EXPECT_TRUE(sim::Simulator(plan.final_state).shapes().contains(target)) << target.to_ascii();
    EXPECT_NEAR(plan.cost, total_cost(plan.motions), 1e-9);
    EXPECT_GE(plan.n_local, static_cast<int>(plan.steps.size()));
    EXPECT_GE(plan.n_config, static_cast<int>(plan.steps.size()) + 1);
    for (const PlanStep& step : plan.steps) {
      EXPECT_TRUE(step.plan.success() || step.plan.outcome != LocalOutcome::kRejected);
    }
  }
}

// The contract of a plan: its motions, replayed from its start in one simulated world with
// nothing added, end every segment exactly where the plan says, and the end holds the target.
// Over seeded random instances, planned with options on threads and variants on threads; and
// threads never change the plan.
TEST(GlobalPlanner, APlanIsWhatItsMotionsDoFromItsStartInOneWorld) {
  int plans = 0;
  for (const auto& [cubes, seed] : std::vector<std::pair<int, std::uint64_t>>{
           {3, 1}, {4, 2}, {4, 3}, {5, 4}, {5, 6}, {6, 7}}) {
    const Polyomino target = random_target(cubes, cubes / 2, seed);
    const Configuration start = scattered(target, seed);
    GlobalPlannerOptions ahead;  // two options planned at once
    ahead.jobs = 2;
    GlobalPlannerOptions variants;  // one option at a time, its variants on threads
    variants.jobs = 1;
    variants.local.parallel = true;
    GlobalPlannerOptions serial;
    serial.jobs = 1;
    serial.local.parallel = false;
    const GlobalPlan plan = plan_global(start, target, ahead);
    for (const GlobalPlannerOptions* o : {&variants, &serial}) {
      const GlobalPlan other = plan_global(start, target, *o);
      ASSERT_EQ(other.motions, plan.motions) << target.to_ascii();
      ASSERT_EQ(other.final_state, plan.final_state);
    }
    if (!plan.success) continue;
    ++plans;
    const std::vector<PlanSegment> segments = plan_segments(plan);
    ASSERT_EQ(segments.size(), plan.steps.size() + (plan.settle.empty() ? 0 : 1));
    // The segments' motions are the plan's motions, in order.
    std::vector<Motion> joined;
    for (const PlanSegment& s : segments) joined.insert(joined.end(), s.motions.begin(), s.motions.end());
    EXPECT_EQ(joined, plan.motions);
    const PlanReplay replay = replay_segments(start, segments);
    for (std::size_t k = 0; k < segments.size(); ++k) {
      EXPECT_TRUE(replay.segments[k].exact) << segments[k].label << " of\n" << target.to_ascii();
    }
    EXPECT_EQ(replay.final_state, plan.final_state);
    EXPECT_TRUE(sim::Simulator(replay.final_state).shapes().contains(target)) << target.to_ascii();
    // And one replay of all the motions at once ends there too.
    sim::Simulator once(start);
    sim::replay(once, plan.motions);
    EXPECT_EQ(once.snapshot(), plan.final_state);
  }
  EXPECT_GE(plans, 5);
}

TEST(GlobalPlanner, FailsAtOnceWhenTheStartIsNotInTheAssemblyGraph) {
  // The target is a vertical domino; the start holds a horizontal red-blue pair, which no cut
  // of the target makes.
  const Polyomino target = shape_from_rows({"R", "B"});
  Configuration start = empty_workspace(40, 40, kR);
  start.cubes = place_shape(shape_from_rows({"RB"}), {{20 * kR, 20 * kR}, 0.0}, kR);
  const GlobalPlan plan = plan_global(start, target);
  EXPECT_FALSE(plan.success);
  EXPECT_NE(plan.failure.find("not a node of the assembly graph"), std::string::npos) << plan.failure;
  EXPECT_EQ(plan.n_local, 0);
  EXPECT_FALSE(plan.start_in_graph);
  // The pair is no part of the target: a hand must pull both of its cubes apart.
  EXPECT_EQ(plan.to_separate, (std::vector<int>{0, 1}));
  // And cube counts that cannot make the target say so.
  Configuration three = start;
  three.cubes.push_back({CubeType::kRed, {{5 * kR, 5 * kR}, 0.0}, std::nullopt});
  EXPECT_NE(plan_global(three, target).failure.find("2 red and 1 blue"), std::string::npos);
}

TEST(GlobalPlanner, NamesTheStructuresAHandMustPullApart) {
  // Target: the 2x2 checkerboard, whose columns are R over B and B over R.
  const Polyomino target = shape_from_rows({"RB", "BR"});
  const auto two = [](const Polyomino& first, const Polyomino& second) {
    Configuration c = empty_workspace(60, 60, kR);
    c.cubes = place_shape(first, {{15 * kR, 15 * kR}, 0.0}, kR);
    for (const CubeState& cube : place_shape(second, {{45 * kR, 45 * kR}, 0.0}, kR)) c.cubes.push_back(cube);
    return c;
  };
  // A lone blue cube and a column of three, which is no part of the target: the column's
  // cubes (1, 2, 3) are named, the lone cube (0) is not.
  EXPECT_EQ(plan_global(two(shape_from_rows({"B"}), shape_from_rows({"R", "B", "R"})), target).to_separate,
            (std::vector<int>{1, 2, 3}));
  // Two R-over-B columns: each is a part, but no node holds both; the largest structure (the
  // first of equals) is named.
  const GlobalPlan plan = plan_global(two(shape_from_rows({"R", "B"}), shape_from_rows({"R", "B"})), target);
  EXPECT_FALSE(plan.success);
  EXPECT_EQ(plan.to_separate, (std::vector<int>{0, 1}));
  // A start in the graph names nothing.
  EXPECT_TRUE(plan_global(two(shape_from_rows({"R", "B"}), shape_from_rows({"B", "R"})), target).to_separate.empty());
}

TEST(GlobalPlanner, SaysWhenEveryOptionWasTried) {
  // A movement budget no walk fits in: every option fails, none moves the workspace on.
  const Polyomino target = shape_from_rows({"R", "B"});
  Configuration start = empty_workspace(40, 40, kR);
  start.cubes = {{CubeType::kRed, {{10 * kR, 10 * kR}, 0.0}, std::nullopt},
                 {CubeType::kBlue, {{30 * kR, 30 * kR}, 0.0}, std::nullopt}};
  GlobalPlannerOptions options;
  options.local.budget_factor = 1e-3;
  const GlobalPlan plan = plan_global(start, target, options);
  EXPECT_FALSE(plan.success);
  EXPECT_EQ(plan.failure, "no connection option left to try");
  EXPECT_TRUE(plan.exhausted);
  EXPECT_FALSE(plan.timed_out);
  EXPECT_TRUE(plan.to_separate.empty());
}

TEST(GlobalPlanner, HonoursTheTimeLimit) {
  // Twelve cubes take far longer than 50 ms to assemble.
  const Polyomino target = random_target(12, 6, 5);
  GlobalPlannerOptions options;
  options.timeout_s = 0.05;
  const GlobalPlan plan = plan_global(scattered(target, 5), target, options);
  EXPECT_FALSE(plan.success);
  EXPECT_EQ(plan.failure, "time limit");
  EXPECT_TRUE(plan.timed_out);
  EXPECT_FALSE(plan.exhausted);
  // A local plan in flight stops at the deadline too; allow one simulator motion of slack.
  EXPECT_LT(plan.planning_time_s, options.timeout_s + 0.5);
}

// The time limit covers building the target's graph: an 8x8 checkerboard's ran for minutes,
// until memory ran out, before the search ever looked at the clock (a 5x5 one's reaches the
// edge cap after 15 s). Past its deadline the build stops at its first look, after
// kTcsaCheckWork joins and edges, and the plan fails with "time limit", saying how far the
// graph got.
TEST(GlobalPlanner, TheTimeLimitCoversBuildingTheAssemblyGraph) {
  const Polyomino board = named_shape("5x5", Colouring::kCheckerboard).shape;
  RandomConfigurationOptions o;
  o.workspace = {60 * kR, 60 * kR};
  o.cube_radius = kR;
  o.allow_contacts = false;
  const Configuration start = random_configuration(board, o, 1);
  GlobalPlannerOptions options;
  options.timeout_s = 0.0;  // over before the build's first look at the clock
  const GlobalPlan plan = plan_global(start, board, options);
  EXPECT_FALSE(plan.success);
  EXPECT_EQ(plan.failure, "time limit");
  EXPECT_GT(plan.tcsa_edges, 0u);
  EXPECT_LT(plan.tcsa_edges, kTcsaCheckWork);
  EXPECT_LE(plan.tcsa_nodes, plan.tcsa_edges + 1);
  EXPECT_EQ(plan.n_local, 0);
  EXPECT_EQ(plan.final_state, start);
  // Asked to stop, the build stops as soon: "cancelled".
  std::stop_source stop;
  stop.request_stop();
  GlobalPlannerOptions stopped;
  stopped.stop = stop.get_token();
  const GlobalPlan cancelled = plan_global(start, board, stopped);
  EXPECT_EQ(cancelled.failure, "cancelled");
  EXPECT_EQ(cancelled.tcsa_edges, plan.tcsa_edges);
}

TEST(GlobalPlanner, StopsWhenAsked) {
  // A goal change or SIGTERM asks the running plan to stop: here after its first local plan.
  const Polyomino target = random_target(12, 6, 5);
  std::stop_source stop;
  GlobalPlannerOptions options;
  options.stop = stop.get_token();
  int local_plans = 0;
  options.on_local_plan = [&](const SearchEvent&) {
    ++local_plans;
    stop.request_stop();
  };
  const GlobalPlan plan = plan_global(scattered(target, 5), target, options);
  EXPECT_FALSE(plan.success);
  EXPECT_EQ(plan.failure, "cancelled");
  EXPECT_LE(local_plans, 2);  // the one that asked, and at most one planned ahead beside it
  // A local plan asked to stop before it starts simulating stops at its first check.
  const Configuration start = scattered(shape_from_rows({"RB"}), 2);
  std::stop_source stopped;
  stopped.request_stop();
  const LocalPlan local = plan_local(start, {0, Face::kEast, 1, Face::kWest}, {}, {}, {}, {std::nullopt, stopped.get_token()});
  EXPECT_EQ(local.outcome, LocalOutcome::kCancelled);
  EXPECT_EQ(local.failure_reason(), "cancelled");
}

TEST(GlobalPlanner, SameInputSamePlan) {
  const Polyomino target = shape_from_rows({"R.", "BR"});
  const Configuration start = scattered(target, 4);
  GlobalPlannerOptions serial;
  serial.local.parallel = false;
  const GlobalPlan a = plan_global(start, target);
  const GlobalPlan b = plan_global(start, target);
  const GlobalPlan c = plan_global(start, target, serial);
  for (const GlobalPlan* p : {&b, &c}) {
    EXPECT_EQ(p->success, a.success);
    EXPECT_EQ(p->motions, a.motions);
    EXPECT_EQ(p->final_state, a.final_state);
    EXPECT_EQ(p->n_local, a.n_local);
    EXPECT_EQ(p->n_config, a.n_config);
  }
}

// Going on past the first plan: the plan kept is never longer than the first, is what its
// motions do, and does not depend on the threads; branches as long as the best are cut.
// Unchecked robustness keeps the local plans cheap; both instances have a shorter plan.
TEST(GlobalPlanner, GoingOnPastTheFirstPlanKeepsTheShortest) {
  for (const std::uint64_t seed : {1, 8}) {
    const Polyomino target = random_target(4, 2, seed);
    const Configuration start = scattered(target, seed);
    GlobalPlannerOptions options;
    options.robustness.replays = 0;
    const GlobalPlan first = plan_global(start, target, options);
    options.effort.improve_local_plans = 12;
    const GlobalPlan best = plan_global(start, target, options);
    ASSERT_TRUE(first.success) << target.to_ascii() << first.failure;
    ASSERT_TRUE(best.success) << target.to_ascii() << best.failure;
    EXPECT_EQ(first.n_plans, 1);
    EXPECT_GT(best.n_plans, 1);
    EXPECT_GT(best.n_pruned, 0);
    EXPECT_LT(best.cost, first.cost) << target.to_ascii();
    EXPECT_LE(best.n_local, first.n_local + options.effort.improve_local_plans) << target.to_ascii();
    EXPECT_NEAR(best.cost, total_cost(best.motions), 1e-9);
    const PlanReplay replay = replay_segments(start, plan_segments(best));
    for (const auto& segment : replay.segments) EXPECT_TRUE(segment.exact) << target.to_ascii();
    EXPECT_EQ(replay.final_state, best.final_state);
    EXPECT_TRUE(sim::Simulator(best.final_state).shapes().contains(target)) << target.to_ascii();
    options.jobs = 1;
    options.local.parallel = false;
    EXPECT_EQ(plan_global(start, target, options).motions, best.motions) << target.to_ascii();
  }
}

// With the search as local planner, the global plan is Align-Walk-Realign's unless the search's
// own is better: never a failure where Align-Walk-Realign succeeds, never costlier, and still
// what its motions do. The work of both runs is counted.
TEST(GlobalPlanner, WithTheSearchIsNeverWorseThanWithAlignWalkRealign) {
  int cheaper = 0;
  for (const auto& [cubes, seed] : std::vector<std::pair<int, std::uint64_t>>{{3, 2}, {3, 4}}) {
    const Polyomino target = random_target(cubes, cubes / 2, seed);
    const Configuration start = scattered(target, seed);
    const GlobalPlan awr = plan_global(start, target);
    GlobalPlannerOptions o;
    o.local.planner = LocalPlannerKind::kSearch;
    const GlobalPlan search = plan_global(start, target, o);
    ASSERT_TRUE(awr.success) << target.to_ascii() << awr.failure;
    ASSERT_TRUE(search.success) << target.to_ascii() << search.failure;
    EXPECT_LE(search.cost, awr.cost + 1e-9) << target.to_ascii();
    cheaper += search.cost < awr.cost - 1e-9;
    EXPECT_GT(search.n_local, awr.n_local);
    EXPECT_GT(search.planning_cpu_s, 0.0);
    sim::Simulator replayed(start);
    sim::replay(replayed, search.motions);
    EXPECT_EQ(replayed.snapshot(), search.final_state);
    EXPECT_TRUE(sim::Simulator(search.final_state).shapes().contains(target)) << target.to_ascii();
  }
  EXPECT_GE(cheaper, 1);
}

TEST(ConnectionOptions, OrderedByEachStrategy) {
  // Target: an L of three cubes plus a fourth. Workspace: a domino (cubes 0, 1) and two single
  // cubes at different distances.
  const Polyomino target = shape_from_rows({"R.", "B.", "RB"});
  Configuration c = empty_workspace(60, 60, kR);
  c.cubes = place_shape(shape_from_rows({"R", "B"}), {{30 * kR, 30 * kR}, 0.0}, kR);  // (0,0)B (0,1)R
  c.cubes.push_back({CubeType::kRed, {{30 * kR, 20 * kR}, 0.0}, std::nullopt});       // 2: 8 r_C below
  c.cubes.push_back({CubeType::kBlue, {{44 * kR, 30 * kR}, 0.0}, std::nullopt});      // 3: 14 r_C east
  const TcsaGraph graph(target);
  const auto structures = find_structures(c);
  const auto node = graph.find(shapes_of(structures));
  ASSERT_TRUE(node.has_value());
  const auto by_distance = connection_options(graph, *node, c, structures, Strategy::kMinDist);
  ASSERT_FALSE(by_distance.empty());
  for (std::size_t k = 1; k < by_distance.size(); ++k) EXPECT_LE(by_distance[k - 1].distance, by_distance[k].distance);
  const auto largest = connection_options(graph, *node, c, structures, Strategy::kGrowLargest);
  const auto smallest = connection_options(graph, *node, c, structures, Strategy::kGrowSmallest);
  ASSERT_EQ(largest.size(), by_distance.size());
  ASSERT_EQ(smallest.size(), by_distance.size());
  for (std::size_t k = 1; k < largest.size(); ++k) {
    EXPECT_GE(largest[k - 1].joined_size, largest[k].joined_size);
    EXPECT_LE(smallest[k - 1].joined_size, smallest[k].joined_size);
    if (largest[k - 1].joined_size == largest[k].joined_size) {
      EXPECT_LE(largest[k - 1].distance, largest[k].distance);
    }
  }
  EXPECT_EQ(largest.front().joined_size, 3u);   // domino + a cube
  EXPECT_EQ(smallest.front().joined_size, 2u);  // the two single cubes
  // Every option names cubes of the two structures its edge joins, never one structure twice.
  for (const ConnectionOption& o : by_distance) {
    EXPECT_NE(structure_of(structures, o.request.cube_a), structure_of(structures, o.request.cube_b));
  }
}

}  // namespace
}  // namespace mmc::planner
