#include "core/polyomino.hpp"

#include <cmath>
#include <set>
#include <unordered_set>

#include <gtest/gtest.h>

#include "tests/support/shapes.hpp"

namespace mmc {
namespace {

using testing::shape_from_rows;

void expect_vec(const Vec2& actual, const Vec2& expected, double tol = 1e-12) {
  EXPECT_NEAR(actual.x(), expected.x(), tol) << "x";
  EXPECT_NEAR(actual.y(), expected.y(), tol) << "y";
}

TEST(Polyomino, TranslationDoesNotChangeEqualityOrHash) {
  const Polyomino a({{{0, 0}, CubeType::kRed}, {{0, 1}, CubeType::kBlue}});
  const Polyomino b({{{5, -3}, CubeType::kRed}, {{5, -2}, CubeType::kBlue}});
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.hash(), b.hash());
  EXPECT_EQ(a.cells().front().pos, (GridPos{0, 0}));
}

TEST(Polyomino, RotationIsADifferentFixedPolyomino) {
  const Polyomino vertical = shape_from_rows({"R", "B"});
  const Polyomino horizontal = shape_from_rows({"RB"});
  EXPECT_NE(vertical, horizontal);
  const Polyomino l = shape_from_rows({"R.", "B.", "RB"});
  const Polyomino l_turned = shape_from_rows({"RBR", "B.."});
  EXPECT_NE(l, l_turned);
  EXPECT_EQ(l.size(), l_turned.size());
}

TEST(Polyomino, SwappingARedAndABlueCubeDiffers) {
  const Polyomino a = shape_from_rows({"RB"});
  const Polyomino b = shape_from_rows({"BR"});
  EXPECT_NE(a, b);
  EXPECT_NE(a.hash(), b.hash());
}

TEST(Polyomino, HashSpreadsOverManyShapes) {
  // Every subset of a 3×3 box in two colourings: distinct shapes should get distinct hashes.
  std::set<Polyomino> shapes;
  std::unordered_set<std::size_t> hashes;
  for (int colouring = 0; colouring < 2; ++colouring) {
    for (int mask = 1; mask < (1 << 9); ++mask) {
      std::vector<Cell> cells;
      for (int k = 0; k < 9; ++k) {
        const bool blue = ((k + colouring) % 2) == 1;
        if (mask & (1 << k)) cells.push_back({{k % 3, k / 3}, blue ? CubeType::kBlue : CubeType::kRed});
      }
      const Polyomino p(cells);
      if (shapes.insert(p).second) hashes.insert(p.hash());
    }
  }
  EXPECT_GT(shapes.size(), 500u);
  EXPECT_EQ(hashes.size(), shapes.size());
}

TEST(Polyomino, RejectsTwoCellsInOnePlace) {
  EXPECT_THROW(Polyomino({{{0, 0}, CubeType::kRed}, {{0, 0}, CubeType::kBlue}}), std::invalid_argument);
}

TEST(Polyomino, ValidityIsAboutSameTypeEastWestNeighbours) {
  EXPECT_TRUE(shape_from_rows({"RB"}).is_valid());
  EXPECT_FALSE(shape_from_rows({"RR"}).is_valid());
  EXPECT_FALSE(shape_from_rows({"BB"}).is_valid());
  EXPECT_TRUE(shape_from_rows({"R", "R"}).is_valid());  // north–south always attract
  EXPECT_TRUE(shape_from_rows({"RBR", "BRB"}).is_valid());
  EXPECT_FALSE(shape_from_rows({"RBR", "BBR"}).is_valid());
}

TEST(Polyomino, ConnectivityAndFreeFaces) {
  EXPECT_TRUE(shape_from_rows({"RB", "B."}).is_connected());
  EXPECT_FALSE(shape_from_rows({"R.", ".B"}).is_connected());
  const Polyomino domino = shape_from_rows({"RB"});
  EXPECT_EQ(domino.free_faces().size(), 6u);
  EXPECT_FALSE(domino.is_free({{0, 0}, Face::kEast}));
  EXPECT_TRUE(domino.is_free({{0, 0}, Face::kWest}));
  EXPECT_FALSE(domino.is_free({{4, 4}, Face::kWest}));  // no such cell
  const Polyomino square = shape_from_rows({"RB", "BR"});
  EXPECT_EQ(square.free_faces().size(), 8u);
}

TEST(Polyomino, BoundingBoxAndCentreOfMass) {
  const Polyomino l = shape_from_rows({"R.", "B.", "RB"});
  EXPECT_EQ(l.bounding_box().width(), 2);
  EXPECT_EQ(l.bounding_box().height(), 3);
  // Cells (0,0), (1,0), (0,1), (0,2) at spacing 2 r: mean (0.5, 0.75)·2r.
  expect_vec(l.center_of_mass(1.0), {0.5, 1.5});
  expect_vec(l.center_of_mass(0.5), {0.25, 0.75});
}

// Pivot points by hand, r_C = 1 (cells 2 apart, cell (0,0) centred at the origin).
TEST(Polyomino, PivotPointsOfASingleCube) {
  const Polyomino p = Polyomino::single(CubeType::kRed);
  expect_vec(p.north_pivot_edge(1.0).midpoint(), {0.0, 1.0});
  expect_vec(p.south_pivot_edge(1.0).midpoint(), {0.0, -1.0});
  expect_vec(p.north_pivot_edge(1.0).west_end, {-1.0, 1.0});
  expect_vec(p.north_pivot_edge(1.0).east_end, {1.0, 1.0});
  expect_vec(p.pivot_axis(1.0), {0.0, 2.0});
}

TEST(Polyomino, PivotPointsOfAVerticalDomino) {
  const Polyomino p = shape_from_rows({"R", "B"});
  expect_vec(p.north_pivot_edge(1.0).midpoint(), {0.0, 3.0});
  expect_vec(p.south_pivot_edge(1.0).midpoint(), {0.0, -1.0});
  expect_vec(p.pivot_axis(1.0), {0.0, 4.0});
}

TEST(Polyomino, PivotPointsOfAnLTetromino) {
  const Polyomino p = shape_from_rows({"R.", "B.", "RB"});
  expect_vec(p.north_pivot_edge(1.0).midpoint(), {0.0, 5.0});   // top row: cell (0,2) only
  expect_vec(p.south_pivot_edge(1.0).midpoint(), {1.0, -1.0});  // bottom row: x from −1 to 3
  expect_vec(p.pivot_axis(1.0), {-1.0, 6.0});
}

TEST(Polyomino, PivotPointsOfATTetromino) {
  const Polyomino p = shape_from_rows({"RBR", ".R."});
  expect_vec(p.north_pivot_edge(1.0).midpoint(), {2.0, 3.0});
  expect_vec(p.north_pivot_edge(1.0).west_end, {-1.0, 3.0});
  expect_vec(p.north_pivot_edge(1.0).east_end, {5.0, 3.0});
  expect_vec(p.south_pivot_edge(1.0).midpoint(), {2.0, -1.0});
  expect_vec(p.pivot_axis(1.0), {0.0, 4.0});
}

TEST(Polyomino, PivotEdgeSpansAGapInTheTopRow) {
  // A U: the top row has cubes at x = 0 and x = 2 only; the edge still runs from the west-most
  // to the east-most extent, so its midpoint is above the empty middle cell.
  const Polyomino p = shape_from_rows({"B.B", "RBR"});
  expect_vec(p.north_pivot_edge(1.0).west_end, {-1.0, 3.0});
  expect_vec(p.north_pivot_edge(1.0).east_end, {5.0, 3.0});
  expect_vec(p.north_pivot_edge(1.0).midpoint(), {2.0, 3.0});
  expect_vec(p.pivot_axis(1.0), {0.0, 4.0});
}

// One cycle done by hand: rotate about the north point by −α/2, about the (moved) south point
// by +α, about the (moved) north point by −α/2; the net motion is a translation.
Vec2 walk_by_composing_rotations(const Polyomino& p, double alpha, double r) {
  const auto turn_about = [](const Vec2& x, const Vec2& pivot, double a) {
    return Vec2(pivot + rotate(x - pivot, a));
  };
  Vec2 north = p.north_pivot_edge(r).midpoint();
  Vec2 south = p.south_pivot_edge(r).midpoint();
  Vec2 probe = p.center_of_mass(r) + Vec2(0.3, -0.2);
  const Vec2 start = probe;
  south = turn_about(south, north, -alpha / 2);
  probe = turn_about(probe, north, -alpha / 2);
  north = turn_about(north, south, alpha);
  probe = turn_about(probe, south, alpha);
  probe = turn_about(probe, north, -alpha / 2);
  return probe - start;
}

TEST(Polyomino, WalkDisplacementMatchesTheFormulaAndTheRotations) {
  const std::vector<Polyomino> shapes = {
      Polyomino::single(CubeType::kBlue), shape_from_rows({"R", "B"}),
      shape_from_rows({"R.", "B.", "RB"}), shape_from_rows({"RBR", ".R."}),
      shape_from_rows({"B.B", "RBR"}), shape_from_rows({"..R", "RBR"})};
  for (const Polyomino& p : shapes) {
    for (double alpha_deg : {10.0, 20.0, 40.0, -30.0}) {
      const double alpha = radians(alpha_deg);
      const Vec2 a = p.pivot_axis(0.5);
      const Vec2 d = p.walk_displacement(alpha, 0.5);
      EXPECT_NEAR(d.norm(), 2.0 * std::sin(std::abs(alpha) / 2) * a.norm(), 1e-12);
      EXPECT_NEAR(d.dot(a), 0.0, 1e-12);
      const Vec2 by_hand = walk_by_composing_rotations(p, alpha, 0.5);
      EXPECT_NEAR((d - by_hand).norm(), 0.0, 1e-12) << p.to_ascii() << alpha_deg;
    }
  }
  // Positive α walks a single upright cube west.
  const Vec2 d = Polyomino::single(CubeType::kRed).walk_displacement(radians(40.0), 1.0);
  EXPECT_LT(d.x(), 0.0);
  EXPECT_NEAR(d.x(), -4.0 * std::sin(radians(20.0)), 1e-12);
}

TEST(Join, PlacesBAcrossTheFaceOfA) {
  const Polyomino a = shape_from_rows({"R"});
  const Polyomino b = shape_from_rows({"B"});
  const JoinResult east = join(a, {{0, 0}, Face::kEast}, b, {{0, 0}, Face::kWest});
  ASSERT_EQ(east.status, JoinStatus::kOk);
  EXPECT_EQ(east.shape, shape_from_rows({"RB"}));
  const JoinResult west = join(a, {{0, 0}, Face::kWest}, b, {{0, 0}, Face::kEast});
  ASSERT_EQ(west.status, JoinStatus::kOk);
  EXPECT_EQ(west.shape, shape_from_rows({"BR"}));
  // Shifts map old cells to new ones.
  EXPECT_EQ(west.shape.find(GridPos{0, 0}.shifted(west.a_shift))->type, CubeType::kRed);
  EXPECT_EQ(west.shape.find(GridPos{0, 0}.shifted(west.b_shift))->type, CubeType::kBlue);
}

TEST(Join, RejectsOverlapOccupiedFacesAndNonOppositeFaces) {
  const Polyomino l = shape_from_rows({"R.", "BR"});  // cells (0,0) B, (1,0) R, (0,1) R
  const Polyomino domino = shape_from_rows({"BR"});
  // The domino's east cell north of (1,0) puts its west cell on (0,1), which is taken.
  EXPECT_EQ(join(l, {{1, 0}, Face::kNorth}, domino, {{1, 0}, Face::kSouth}).status, JoinStatus::kOverlap);
  EXPECT_EQ(join(l, {{0, 0}, Face::kEast}, domino, {{0, 0}, Face::kWest}).status, JoinStatus::kFaceNotFree);
  EXPECT_EQ(join(l, {{1, 0}, Face::kEast}, domino, {{0, 0}, Face::kEast}).status, JoinStatus::kNotOpposite);
  EXPECT_EQ(join(l, {{5, 5}, Face::kEast}, domino, {{0, 0}, Face::kWest}).status, JoinStatus::kNoSuchCell);
  const JoinResult ok = join(l, {{1, 0}, Face::kEast}, domino, {{0, 0}, Face::kWest});
  ASSERT_EQ(ok.status, JoinStatus::kOk);
  EXPECT_EQ(ok.shape, shape_from_rows({"R...", "BRBR"}));
  EXPECT_TRUE(ok.shape.is_valid());
  // An invalid result is still a join; the caller checks validity.
  const Polyomino red = Polyomino::single(CubeType::kRed);
  const JoinResult reds = join(red, {{0, 0}, Face::kEast}, red, {{0, 0}, Face::kWest});
  ASSERT_EQ(reds.status, JoinStatus::kOk);
  EXPECT_FALSE(reds.shape.is_valid());
}

TEST(Polyomino, AsciiRowsRunNorthToSouth) {
  EXPECT_EQ(shape_from_rows({"R.", "BR"}).to_ascii(), "R.\nBR\n");
}

}  // namespace
}  // namespace mmc
