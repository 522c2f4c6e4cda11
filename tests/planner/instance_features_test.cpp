// The features of an instance: target geometry and start layout, and their place in the records.

#include "planner/instance_features.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "planner/experiment_record.hpp"
#include "tests/support/shapes.hpp"

namespace mmc::planner {
namespace {

using testing::shape_from_rows;

constexpr double kR = 0.001;  // r_C, metres

Configuration table_of(std::vector<Vec2> centres_rc, double width_rc, double height_rc) {
  Configuration c;
  c.cube_radius = kR;
  c.workspace = {width_rc * kR, height_rc * kR};
  for (const Vec2& p : centres_rc) c.cubes.push_back({CubeType::kRed, {p * kR, 0.0}, std::nullopt});
  return c;
}

TEST(InstanceFeatures, HolesAreTheEmptyCellsNoPathLeadsOutOf) {
  EXPECT_EQ(enclosed_cells(shape_from_rows({"RBR", "B.B", "RBR"})), 1);
  EXPECT_EQ(enclosed_cells(shape_from_rows({"RBRB", "B..R", "RBRB"})), 2);
  EXPECT_EQ(enclosed_cells(shape_from_rows({"RBR", "B.B", "R.R"})), 0);  // a bay open to the south
  EXPECT_EQ(enclosed_cells(shape_from_rows({"RB"})), 0);
}

TEST(InstanceFeatures, TargetGeometryCountsFacesCutsAndCaves) {
  const Polyomino u = shape_from_rows({"B.B", "RBR"});
  const InstanceFeatures f = instance_features(u, table_of({{10, 10}}, 40, 20), 5.0, {});
  EXPECT_EQ(f.cubes, 5);
  EXPECT_DOUBLE_EQ(f.red_fraction, 2.0 / 5.0);
  EXPECT_EQ(f.target_width, 3);
  EXPECT_EQ(f.target_height, 2);
  EXPECT_EQ(f.target_perimeter, 12);  // 5 cubes × 4 faces − 2 × 4 shared
  EXPECT_EQ(f.caves, 1);              // the middle cube's north face
  EXPECT_EQ(f.holes, 0);
  EXPECT_EQ(f.two_cuts, static_cast<int>(monotone_two_cuts(u).size()));
  EXPECT_GT(f.two_cuts, 0);
  EXPECT_DOUBLE_EQ(f.workspace_area_rc2, 800.0);
  EXPECT_DOUBLE_EQ(f.workspace_aspect, 2.0);
}

TEST(InstanceFeatures, TheStartGivesItsNearestPairsAndWalls) {
  // Three lone cubes: two 3 r_C apart, the third 12 r_C from the nearer of them.
  const Configuration start = table_of({{10, 10}, {13, 10}, {25, 10}}, 40, 30);
  const InstanceFeatures f = instance_features(shape_from_rows({"RBR"}), start, 5.0, {});
  EXPECT_EQ(f.start_structures, 3);
  EXPECT_NEAR(f.nearest_pair_rc, 3.0, 1e-9);
  EXPECT_EQ(f.pairs_within_critical, 1);
  EXPECT_NEAR(f.nearest_wall_rc, 10.0, 1e-9);
  EXPECT_NEAR(f.mean_wall_rc, (10.0 + 10.0 + 10.0) / 3.0, 1e-9);
  // Cubes of one structure are not a pair: two cubes joined north to south, and one alone.
  const Configuration joined = table_of({{10, 10}, {10, 12}, {18, 10}}, 40, 30);
  const InstanceFeatures g = instance_features(shape_from_rows({"RBR"}), joined, 5.0, {});
  EXPECT_EQ(g.start_structures, 2);
  EXPECT_NEAR(g.nearest_pair_rc, 8.0, 1e-9);
  EXPECT_EQ(g.pairs_within_critical, 0);
}

TEST(InstanceFeatures, JsonRoundTripIsExactAndNegativeCountsAreErrors) {
  const InstanceFeatures f = instance_features(shape_from_rows({"RBR", "B.B", "RBR"}),
                                               table_of({{5, 6}, {9, 9}}, 30, 30), 5.0, {});
  const nlohmann::json j = nlohmann::json::parse(to_json(f).dump());
  EXPECT_EQ(instance_features_from_json(JsonReader(j, "features")), f);
  nlohmann::json bad = j;
  bad["holes"] = -1;
  EXPECT_THROW(instance_features_from_json(JsonReader(bad, "features")), UserError);
}

TEST(InstanceFeatures, RecordsWithoutFeaturesGetThemFromTheirInstance) {
  const ParameterPoint point{0, "n=4", {4, 2, 30.0, 30.0, "", ""}};
  SuiteOptions options;
  options.strategies = {Strategy::kMinDist};
  const Instance instance = point_instances(Suite::kSize, point, 0, options).front();
  const sim::SimParams sim;
  const InstanceFeatures features =
      instance_features(instance.target.shape, instance.start, sim.magnet.critical_distance, sim.connection);
  GlobalPlan plan;
  plan.failure = "no connection option left to try";
  nlohmann::json line = nlohmann::json::parse(to_json(make_record(instance, 10.0, features, true, plan)).dump());
  line.erase("features");
  EXPECT_EQ(experiment_record_from_json(JsonReader(line, "line")).features, features);
}

}  // namespace
}  // namespace mmc::planner
