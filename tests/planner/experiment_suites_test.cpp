// The experiment suites: their points, sizes, determinism and the independence of instances.

#include "planner/experiment_suites.hpp"

#include <map>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/structures.hpp"
#include "planner/shape_library.hpp"

namespace mmc::planner {
namespace {

using ::testing::HasSubstr;

std::vector<std::string> labels(Suite suite) {
  std::vector<std::string> result;
  for (const ParameterPoint& p : suite_points(suite)) result.push_back(p.label);
  return result;
}

std::map<std::string, Instance> by_key(const std::vector<Instance>& instances) {
  std::map<std::string, Instance> map;
  for (const Instance& i : instances) map.emplace(i.key(), i);
  return map;
}

TEST(ExperimentSuites, PointsOfEverySuite) {
  EXPECT_THAT(labels(Suite::kSize), ::testing::ElementsAre("n=5", "n=6", "n=7", "n=8", "n=9", "n=10", "n=11", "n=12"));
  for (const ParameterPoint& p : suite_points(Suite::kSize)) {
    EXPECT_EQ(p.parameters.red, p.parameters.cubes / 2);
    EXPECT_EQ(p.parameters.workspace_width, 50.0);
    EXPECT_EQ(p.parameters.workspace_height, 50.0);
  }
  EXPECT_THAT(labels(Suite::kWorkspace),
              ::testing::ElementsAre("30x30", "50x50", "70x70", "100x100", "70x35", "35x70", "100x25", "25x100"));
  EXPECT_EQ(suite_points(Suite::kWorkspace)[6].parameters.workspace_width, 100.0);
  EXPECT_EQ(suite_points(Suite::kWorkspace)[6].parameters.workspace_height, 25.0);
  const std::vector<ParameterPoint> ratio = suite_points(Suite::kRatio);
  ASSERT_EQ(ratio.size(), 11u);
  for (int red = 0; red <= 10; ++red) {
    const ParameterPoint& p = ratio[static_cast<std::size_t>(red)];
    EXPECT_EQ(p.label, "n_red=" + std::to_string(red));
    EXPECT_EQ(p.parameters.cubes, 10);
    EXPECT_EQ(p.parameters.red, red);
  }
  EXPECT_THAT(labels(Suite::kReliability), ::testing::ElementsAre("n=8", "n=10"));
  EXPECT_EQ(suite_points(Suite::kReliability)[1].parameters.cubes, 10);
  EXPECT_EQ(suite_points(Suite::kReliability)[1].parameters.red, 5);

  // The shapes suite is shapes_suite(), point by point, with the shape's own counts.
  const std::vector<Target> shapes = shapes_suite();
  const std::vector<ParameterPoint> points = suite_points(Suite::kShapes);
  ASSERT_EQ(points.size(), shapes.size());
  EXPECT_EQ(points.front().label, "3x3-columns");
  EXPECT_EQ(points.back().label, "plus-checkerboard");
  for (std::size_t i = 0; i < points.size(); ++i) {
    const InstanceParameters& p = points[i].parameters;
    EXPECT_EQ(named_shape(p.shape, parse_colouring(p.colouring).value()), shapes[i]);
    EXPECT_EQ(p.cubes, static_cast<int>(shapes[i].shape.size()));
    EXPECT_EQ(p.red, static_cast<int>(shapes[i].shape.count(CubeType::kRed)));
  }
}

TEST(ExperimentSuites, PointsAreNumberedInOrderWithUniqueLabelsWithoutSpaces) {
  for (const Suite suite : kAllSuites) {
    std::set<std::string> seen;
    const std::vector<ParameterPoint> points = suite_points(suite);
    for (std::size_t i = 0; i < points.size(); ++i) {
      EXPECT_EQ(points[i].index, static_cast<int>(i));
      EXPECT_TRUE(seen.insert(points[i].label).second) << points[i].label;
      EXPECT_EQ(points[i].label.find(' '), std::string::npos) << points[i].label;
    }
    EXPECT_EQ(parse_suite(to_string(suite)), suite);
  }
  EXPECT_EQ(parse_suite("sizes"), std::nullopt);
}

TEST(ExperimentSuites, InstancesArePointsTimesSamplesTimesStrategiesWithUniqueKeys) {
  SuiteOptions options;
  options.samples = 2;
  for (const Suite suite : kAllSuites) {
    const std::vector<Instance> instances = suite_instances(suite, options);
    EXPECT_EQ(instances.size(), suite_points(suite).size() * 2 * 3) << to_string(suite);
    EXPECT_EQ(by_key(instances).size(), instances.size()) << to_string(suite);
  }
  options.strategies = {Strategy::kGrowSmallest};
  EXPECT_EQ(suite_instances(Suite::kRatio, options).size(), 11u * 2);
}

TEST(ExperimentSuites, SameOptionsGiveTheSameInstances) {
  SuiteOptions options;
  options.samples = 3;
  const std::vector<Instance> a = suite_instances(Suite::kSize, options);
  const std::vector<Instance> b = suite_instances(Suite::kSize, options);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].key(), b[i].key());
    EXPECT_EQ(a[i].target, b[i].target);
    EXPECT_EQ(a[i].start, b[i].start);
  }
  options.seed = 2;
  const std::vector<Instance> other = suite_instances(Suite::kSize, options);
  EXPECT_NE(other.front().start, a.front().start);
  EXPECT_NE(other.front().key(), a.front().key());
}

TEST(ExperimentSuites, AnInstanceDoesNotDependOnWhatElseRuns) {
  SuiteOptions all;
  all.samples = 3;
  const auto full = by_key(suite_instances(Suite::kWorkspace, all));
  SuiteOptions part;
  part.samples = 2;
  part.points = {"100x25", "30x30"};
  part.strategies = {Strategy::kGrowLargest};
  const std::vector<Instance> subset = suite_instances(Suite::kWorkspace, part);
  ASSERT_EQ(subset.size(), 4u);
  for (const Instance& i : subset) {
    ASSERT_TRUE(full.contains(i.key())) << i.key();
    EXPECT_EQ(full.at(i.key()).target, i.target);
    EXPECT_EQ(full.at(i.key()).start, i.start);
    EXPECT_EQ(full.at(i.key()).seed, i.seed);
  }
  // Points come in the suite's order, whatever the order asked for.
  EXPECT_EQ(subset[0].point.label, "30x30");
}

TEST(ExperimentSuites, StrategiesOfASamplePlanTheSameProblemAndRotate) {
  SuiteOptions options;
  options.samples = 2;
  const std::vector<Instance> instances = suite_instances(Suite::kSize, options);
  std::vector<Strategy> firsts;
  for (std::size_t g = 0; g < instances.size(); g += 3) {
    std::set<Strategy> strategies;
    for (std::size_t k = g; k < g + 3; ++k) {
      EXPECT_EQ(instances[k].start, instances[g].start);
      EXPECT_EQ(instances[k].target, instances[g].target);
      EXPECT_EQ(instances[k].point, instances[g].point);
      strategies.insert(instances[k].strategy);
    }
    EXPECT_EQ(strategies.size(), 3u);
    firsts.push_back(instances[g].strategy);
  }
  EXPECT_EQ(firsts[0], Strategy::kMinDist);
  EXPECT_EQ(firsts[1], Strategy::kGrowLargest);
  EXPECT_EQ(firsts[2], Strategy::kGrowSmallest);
}

TEST(ExperimentSuites, TargetsAndStartsMatchTheirPoint) {
  SuiteOptions options;
  options.samples = 2;
  options.strategies = {Strategy::kMinDist};
  for (const Suite suite : {Suite::kSize, Suite::kShapes, Suite::kWorkspace, Suite::kRatio}) {
    for (const Instance& i : suite_instances(suite, options)) {
      const InstanceParameters& p = i.point.parameters;
      ASSERT_EQ(i.target.shape.size(), static_cast<std::size_t>(p.cubes)) << i.key();
      EXPECT_EQ(i.target.shape.count(CubeType::kRed), static_cast<std::size_t>(p.red)) << i.key();
      EXPECT_TRUE(i.target.shape.is_valid()) << i.key();
      EXPECT_DOUBLE_EQ(i.start.workspace.width, p.workspace_width * options.cube_radius) << i.key();
      EXPECT_DOUBLE_EQ(i.start.workspace.height, p.workspace_height * options.cube_radius) << i.key();
      ASSERT_EQ(i.start.cubes.size(), i.target.shape.size()) << i.key();
      // Every cube starts alone by default.
      EXPECT_EQ(find_structures(i.start).size(), i.start.cubes.size()) << i.key();
    }
  }
}

TEST(ExperimentSuites, ReliabilityInstancesAreTheirOwnAndCarryASeedForTheReplays) {
  SuiteOptions options;
  options.samples = 2;
  options.strategies = {Strategy::kMinDist};
  const std::vector<Instance> instances = suite_instances(Suite::kReliability, options);
  ASSERT_EQ(instances.size(), 4u);
  std::set<std::uint64_t> seeds;
  for (const Instance& i : instances) {
    seeds.insert(i.perturbation_seed);
    EXPECT_EQ(i.start.cubes.size(), static_cast<std::size_t>(i.point.parameters.cubes));
  }
  EXPECT_EQ(seeds.size(), 4u);  // every instance replays from its own moved starts
  // The size suite's n = 8 is another instance than the reliability suite's.
  SuiteOptions size = options;
  size.points = {"n=8"};
  EXPECT_NE(suite_instances(Suite::kSize, size).front().target, instances.front().target);
}

TEST(ExperimentSuites, ContactsAreAllowedOnRequestAndKeyedApart) {
  SuiteOptions options;
  options.samples = 4;
  options.allow_contacts = true;
  options.points = {"25x100"};
  const std::vector<Instance> instances = suite_instances(Suite::kWorkspace, options);
  for (const Instance& i : instances) {
    EXPECT_TRUE(i.allow_contacts);
    EXPECT_THAT(i.key(), ::testing::EndsWith("/contacts"));
  }
  EXPECT_EQ(instances.front().key(), "workspace/25x100/0/seed=1/min-dist/contacts");
}

TEST(ExperimentSuites, BadOptionsAreUserErrors) {
  SuiteOptions options;
  options.points = {"n=5", "n=99"};
  try {
    suite_instances(Suite::kSize, options);
    FAIL() << "an unknown point was accepted";
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr("\"n=99\""));
    EXPECT_THAT(e.what(), HasSubstr("n=5, n=6"));
  }
  options.points.clear();
  options.strategies.clear();
  EXPECT_THROW(suite_instances(Suite::kSize, options), UserError);
}

}  // namespace
}  // namespace mmc::planner
