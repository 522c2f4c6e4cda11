// The kinds of departure of a join's end from its plan, on hand-made ends.

#include "planner/join_departure.hpp"

#include <gtest/gtest.h>

#include "tests/support/shapes.hpp"

namespace mmc::planner {
namespace {

using testing::scene_of;
using testing::shape_from_rows;

constexpr double kR = 0.0005;

// Cubes 0 and 1 are the pair (red, blue), cube 2 a red bystander, cubes 3 and 4 a blue–red pair
// that the plan leaves as it is.
Configuration planned() {
  return scene_of({{shape_from_rows({"RB"}), {10, 10}}, {shape_from_rows({"R"}), {20, 10}},
                   {shape_from_rows({"BR"}), {10, 30}}}, 40, 40, kR);
}

JoinDeparture departure_of(const Configuration& actual) { return classify_departure(planned(), actual, 0, 1); }

TEST(JoinDeparture, TheEndOfThePlanIsNoDeparture) { EXPECT_EQ(departure_of(planned()), JoinDeparture::kNone); }

TEST(JoinDeparture, NamesEachWayAJoinEndsElsewhere) {
  const Polyomino r = shape_from_rows({"R"});
  const Polyomino b = shape_from_rows({"B"});
  const Polyomino br = shape_from_rows({"BR"});
  // The pair still apart.
  EXPECT_EQ(departure_of(scene_of({{r, {10, 10}}, {b, {15, 10}}, {r, {20, 10}}, {br, {10, 30}}}, 40, 40, kR)),
            JoinDeparture::kMissed);
  // Joined, but the blue cube on the red one's west face.
  EXPECT_EQ(departure_of(scene_of({{r, {12, 10}}, {b, {10, 10}}, {r, {20, 10}}, {br, {10, 30}}}, 40, 40, kR)),
            JoinDeparture::kWrongFaces);
  // Joined, and the bystander with them.
  EXPECT_EQ(departure_of(scene_of({{r, {10, 10}}, {b, {12, 10}}, {r, {14, 10}}, {br, {10, 30}}}, 40, 40, kR)),
            JoinDeparture::kExtraJoin);
  // The blue cube joined the bystander instead.
  EXPECT_EQ(departure_of(scene_of({{r, {10, 10}}, {b, {18, 10}}, {r, {20, 10}}, {br, {10, 30}}}, 40, 40, kR)),
            JoinDeparture::kWrongPartner);
  // Joined, but the other pair came apart.
  EXPECT_EQ(departure_of(scene_of({{shape_from_rows({"RB"}), {10, 10}}, {r, {20, 10}}, {b, {10, 30}}, {r, {15, 30}}},
                                  40, 40, kR)),
            JoinDeparture::kBrokeApart);
}

TEST(JoinDeparture, EveryKindHasAName) {
  for (const JoinDeparture d : {JoinDeparture::kNone, JoinDeparture::kMissed, JoinDeparture::kWrongFaces,
                                JoinDeparture::kExtraJoin, JoinDeparture::kWrongPartner, JoinDeparture::kBrokeApart}) {
    EXPECT_NE(to_string(d), "?");
  }
}

}  // namespace
}  // namespace mmc::planner
