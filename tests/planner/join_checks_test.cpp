// Grid checks of a requested join, and the rotation that lines the join up.

#include "planner/join_checks.hpp"

#include <cmath>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "planner/alignment.hpp"
#include "planner/local_planner_options.hpp"
#include "tests/support/shapes.hpp"

namespace mmc::planner {
namespace {

using testing::shape_from_rows;

const Polyomino kRed = Polyomino::single(CubeType::kRed);
const Polyomino kBlue = Polyomino::single(CubeType::kBlue);

TEST(JoinChecks, CavesAreFacesBetweenTwoArms) {
  const Polyomino u = shape_from_rows({"B.B", "RBR"});
  EXPECT_TRUE(in_cave(u, {{1, 0}, Face::kNorth}));
  EXPECT_FALSE(in_cave(u, {{0, 1}, Face::kNorth}));
  const Polyomino l = shape_from_rows({"R.", "BR"});
  EXPECT_FALSE(in_cave(l, {{1, 0}, Face::kNorth}));  // one arm: a corner, not a cave
  const Polyomino c = shape_from_rows({"RB", "B.", "RB"});
  EXPECT_TRUE(in_cave(c, {{0, 1}, Face::kEast}));
}

TEST(JoinChecks, EastWestJoinsComeStraightNorthSouthOnesSideways) {
  const JoinCheck ew = check_join(kRed, {{0, 0}, Face::kEast}, kBlue, {{0, 0}, Face::kWest});
  EXPECT_EQ(ew.failure, JoinFailure::kNone);
  EXPECT_EQ(ew.slide_ins, std::vector<SlideIn>{SlideIn::kStraight});
  EXPECT_EQ(ew.joined, shape_from_rows({"RB"}));
  const JoinCheck ns = check_join(kRed, {{0, 0}, Face::kSouth}, kBlue, {{0, 0}, Face::kNorth});
  EXPECT_EQ(ns.slide_ins, (std::vector<SlideIn>{SlideIn::kFromWest, SlideIn::kFromEast}));
  EXPECT_EQ(ns.joined, shape_from_rows({"R", "B"}));
}

TEST(JoinChecks, SlideInsAvoidCornersBesideTheFace) {
  // A red cube onto the top of an L tromino: from the east it would pass over the corner held
  // by the L's two blue cubes and drop in there; from the west nothing holds it.
  const Polyomino l = shape_from_rows({"B.", "RB"});
  const JoinCheck onto_l = check_join(kRed, {{0, 0}, Face::kSouth}, l, {{0, 1}, Face::kNorth});
  EXPECT_EQ(onto_l.failure, JoinFailure::kNone);
  // (The pair's pivot axes differ, so it also walks in along its diagonal: from above.)
  EXPECT_EQ(onto_l.slide_ins, (std::vector<SlideIn>{SlideIn::kFromWest, SlideIn::kAlongTheWalk}));
  // The same from A's side: an L comes down onto a single cube. Sliding in from the west, the
  // cube passes the L's corner east of its face; from the east, nothing.
  const JoinCheck l_onto = check_join(shape_from_rows({"RB", "B."}), {{0, 0}, Face::kSouth}, kRed, {{0, 0}, Face::kNorth});
  EXPECT_EQ(l_onto.slide_ins, (std::vector<SlideIn>{SlideIn::kFromEast, SlideIn::kAlongTheWalk}));
  // With both ways past a corner, both stay: better a risky way than none.
  const Polyomino t = shape_from_rows({".B.", "BRB"});
  const JoinCheck onto_t = check_join(kRed, {{0, 0}, Face::kSouth}, t, {{1, 1}, Face::kNorth});
  EXPECT_EQ(onto_t.slide_ins, (std::vector<SlideIn>{SlideIn::kFromWest, SlideIn::kFromEast}));
}

TEST(JoinChecks, ASlideInPassesTheCellsAheadOfAAndBehindB) {
  // A domino's west cell onto the middle of a row of three: from the west, the domino's east
  // cell leads past B's face cell; from the east, A's face cell passes B's east cell first.
  const Polyomino domino = shape_from_rows({"RB"});
  const Polyomino row = shape_from_rows({"BRB"});
  const CellFace a_face{{0, 0}, Face::kNorth};
  const CellFace b_face{{1, 0}, Face::kSouth};
  EXPECT_TRUE(slide_in_passes_cells(domino, a_face, row, b_face, SlideIn::kFromWest));
  EXPECT_TRUE(slide_in_passes_cells(domino, a_face, row, b_face, SlideIn::kFromEast));
  // Onto B's east end, from the east nothing leads; from the west the domino's east cell does.
  const CellFace b_east{{2, 0}, Face::kSouth};
  EXPECT_TRUE(slide_in_passes_cells(domino, a_face, row, b_east, SlideIn::kFromWest));
  EXPECT_FALSE(slide_in_passes_cells(domino, a_face, row, b_east, SlideIn::kFromEast));
  // Cells in other rows pass nothing at the join's height; straight ways in never pass.
  const Polyomino tall = shape_from_rows({"R", "B"});
  EXPECT_FALSE(slide_in_passes_cells(tall, {{0, 1}, Face::kNorth}, kRed, {{0, 0}, Face::kSouth}, SlideIn::kFromWest));
  EXPECT_FALSE(slide_in_passes_cells(domino, {{1, 0}, Face::kEast}, kRed, {{0, 0}, Face::kWest}, SlideIn::kStraight));
}

TEST(JoinChecks, PairsWithEqualPivotAxesHaveNoWayInAlongTheWalk) {
  // A cube and a row of three pivot about axes of one length and direction: walking, they
  // keep their distance, so there is no relative walking direction to come in along.
  const Polyomino row = shape_from_rows({"BRB"});
  EXPECT_EQ(relative_walk_direction(kRed, row), Vec2::Zero());
  EXPECT_TRUE(ways_in_along_the_walk(kRed, {{0, 0}, Face::kSouth}, row, {{1, 0}, Face::kNorth}).empty());
  const JoinCheck check = check_join(kRed, {{0, 0}, Face::kSouth}, row, {{1, 0}, Face::kNorth});
  EXPECT_EQ(check.slide_ins, (std::vector<SlideIn>{SlideIn::kFromWest, SlideIn::kFromEast}));
}

TEST(JoinChecks, AWayInAlongTheWalkComesFromASideOfTheJoinClearOfB) {
  // A row of three onto the top of an L-shaped tetromino. The pivot axes are (0, 2) and (2, 4)
  // (in r_C), so the pair walks along ±(1, −1)/√2; only (1, −1) brings A down onto B's face,
  // from the north-west, where no cell of B's row is at the join's height.
  const Polyomino row = shape_from_rows({"RBR"});
  const Polyomino l = shape_from_rows({"..R", "BRB"});
  const CellFace a_face{{1, 0}, Face::kSouth};
  const CellFace b_face{{2, 1}, Face::kNorth};
  const Vec2 w = relative_walk_direction(row, l);
  EXPECT_NEAR(std::abs(w.x()), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(w.x(), -w.y(), 1e-12);
  const std::vector<Vec2> ways = ways_in_along_the_walk(row, a_face, l, b_face);
  ASSERT_EQ(ways.size(), 1u);
  EXPECT_NEAR(ways[0].x(), std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(ways[0].y(), -std::sqrt(0.5), 1e-12);
  // From the west, the row passes the corner beside the L's top: only the east and the walk.
  EXPECT_EQ(check_join(row, a_face, l, b_face).slide_ins, (std::vector<SlideIn>{SlideIn::kFromEast, SlideIn::kAlongTheWalk}));
  // The way back along the walk is clear; the opposite way would take A through B.
  EXPECT_TRUE(way_in_is_clear(row, a_face, l, b_face, ways[0]));
  EXPECT_FALSE(way_in_is_clear(row, a_face, l, b_face, -ways[0]));
}

TEST(JoinChecks, AnEastWestPairThatWalksNorthSouthComesDownAlongTheWalk) {
  // An L tetromino's lower cube west onto the top of a standing domino: the pair walks only
  // north–south (axes (−2, 4) and (0, 4)), and from the south A's top row would cross B.
  const Polyomino l = shape_from_rows({"RBR", "..R"});
  const Polyomino domino = shape_from_rows({"B", "R"});
  const CellFace a_face{{2, 0}, Face::kWest};
  const CellFace b_face{{0, 1}, Face::kEast};
  const std::vector<Vec2> ways = ways_in_along_the_walk(l, a_face, domino, b_face);
  ASSERT_EQ(ways.size(), 1u);
  EXPECT_NEAR(ways[0].x(), 0.0, 1e-12);
  EXPECT_NEAR(ways[0].y(), -1.0, 1e-12);
  EXPECT_FALSE(way_in_is_clear(l, a_face, domino, b_face, {0.0, 1.0}));
}

TEST(JoinChecks, EachFailureInOrder) {
  const Polyomino domino = shape_from_rows({"RB"});
  EXPECT_EQ(check_join(domino, {{0, 0}, Face::kEast}, kBlue, {{0, 0}, Face::kWest}).failure, JoinFailure::kFaceNotFree);
  EXPECT_EQ(check_join(kRed, {{0, 0}, Face::kEast}, kBlue, {{0, 0}, Face::kEast}).failure, JoinFailure::kNotOpposite);
  EXPECT_EQ(check_join(shape_from_rows({"R.", "BR"}), {{1, 0}, Face::kNorth}, shape_from_rows({"BR"}), {{1, 0}, Face::kSouth}).failure,
            JoinFailure::kOverlap);
  EXPECT_EQ(check_join(kRed, {{0, 0}, Face::kEast}, kRed, {{0, 0}, Face::kWest}).failure, JoinFailure::kInvalidResult);
  EXPECT_EQ(check_join(kRed, {{0, 0}, Face::kSouth}, shape_from_rows({"B.B", "RBR"}), {{1, 0}, Face::kNorth}).failure,
            JoinFailure::kCave);
  const JoinCheck blocked = check_join(shape_from_rows({"RB"}), {{0, 0}, Face::kSouth}, shape_from_rows({"B..R", "RBRB"}),
                                       {{1, 0}, Face::kNorth});
  EXPECT_EQ(blocked.failure, JoinFailure::kNoSlideIn);
  EXPECT_TRUE(blocked.slide_ins.empty());
}

TEST(Alignment, FindsTheTurnThatPointsTheFaceAtTheOtherCube) {
  // Two single cubes: turning moves neither (each turns about itself), so only the heading of
  // the face changes, and the best turn points east at the other cube exactly.
  AlignmentGoal g;
  g.center_a = g.cube_a = {0.0, 0.0};
  g.center_b = g.cube_b = {1.0, 1.0};
  g.azimuth = 0.2;
  g.direction = face_normal(Face::kEast);
  const Alignment a = best_alignment(g);
  EXPECT_NEAR(a.error, 0.0, 1e-9);
  EXPECT_NEAR(wrap_angle(g.azimuth + a.beta), kPi / 4, 1e-9);
  EXPECT_NEAR((a.to_aim - Vec2(1.0, 1.0)).norm(), 0.0, 1e-12);
}

TEST(Alignment, UnreachableDirectionsLeaveTheSmallestError) {
  // Cube A far off its structure's centre, B close: A swings on a circle of radius 5 around
  // its centre, so the aim 1 away from that centre cannot always be straight east of A.
  AlignmentGoal g;
  g.center_a = {0.0, 0.0};
  g.cube_a = {5.0, 0.0};
  g.center_b = g.cube_b = {1.0, 0.0};
  g.direction = {1.0, 0.0};
  const Alignment best = best_alignment(g);
  for (double beta = -kPi; beta <= kPi; beta += 0.01) {
    const Vec2 v = rotate(aim_vector_after(g, beta), -beta);
    const double error = std::abs(wrap_angle(heading_of(v)));
    EXPECT_GE(error, best.error - 1e-6) << beta;
  }
  EXPECT_GT(best.error, 0.1);
}

TEST(LocalPlannerOptions, JsonRoundTripAndErrors) {
  LocalPlannerOptions o;
  o.offset = 2.5;
  o.max_rounds = 50;
  o.parallel = false;
  o.planner = LocalPlannerKind::kSearch;
  o.objective = LocalObjective::kSteps;
  o.opening_cycles = {3};
  o.opening_turns = {0.5, kPi};
  o.opening_offsets = {2.4, 3.5};
  o.steps_alpha_far = 1.2;
  const nlohmann::json j = to_json(o);
  const LocalPlannerOptions back = local_planner_options_from_json(JsonReader(j, "local.json"));
  EXPECT_EQ(to_json(back), j);
  const nlohmann::json bad = {{"alpha_far", 4.0}};
  EXPECT_THROW(local_planner_options_from_json(JsonReader(bad, "local.json")), UserError);
  const nlohmann::json unknown = {{"ofset", 2.0}};
  try {
    local_planner_options_from_json(JsonReader(unknown, "local.json"));
    FAIL();
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown key \"ofset\""), std::string::npos);
  }
  for (const nlohmann::json& wrong : {nlohmann::json{{"planner", "optimal"}}, nlohmann::json{{"objective", "time"}},
                                      nlohmann::json{{"opening_cycles", {0}}}, nlohmann::json{{"opening_turns", {4.0}}},
                                      nlohmann::json{{"opening_offsets", {1.0}}}, nlohmann::json{{"steps_alpha_near", 3.5}},
                                      nlohmann::json{{"steps_alpha_far", -1.0}}}) {
    EXPECT_THROW(local_planner_options_from_json(JsonReader(wrong, "local.json")), UserError) << wrong;
  }
}

}  // namespace
}  // namespace mmc::planner
