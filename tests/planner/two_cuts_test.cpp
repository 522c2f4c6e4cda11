// Monotone two-cuts: hand counts on small shapes, and a brute-force check on random shapes.

#include "planner/two_cuts.hpp"

#include <algorithm>
#include <set>

#include <gtest/gtest.h>

#include "planner/instance_generators.hpp"
#include "tests/support/shapes.hpp"

namespace mmc::planner {
namespace {

using testing::shape_from_rows;

// A partition of a shape's cells (by index), cell 0 on side 0.
using Sides = std::vector<char>;

bool cells_connected(const std::vector<Cell>& cells) {
  return Polyomino(cells).is_connected();
}

// The cells test of the header: A and B split by a staircase of the given slope, with A on its
// north side (north-west for rising, north-east for falling).
bool split_with_a_north(const std::vector<Cell>& a, const std::vector<Cell>& b, bool rising) {
  for (const Cell& ca : a) {
    for (const Cell& cb : b) {
      const bool beside = rising ? cb.pos.x <= ca.pos.x : cb.pos.x >= ca.pos.x;
      if (beside && cb.pos.y >= ca.pos.y) return false;
    }
  }
  return true;
}

struct Expected {
  bool rising = false;
  bool falling = false;
};

// Every partition into two connected pieces that a monotone staircase makes, by brute force.
std::map<Sides, Expected> brute_force_cuts(const Polyomino& shape) {
  const std::vector<Cell>& cells = shape.cells();
  const std::size_t n = cells.size();
  std::map<Sides, Expected> cuts;
  for (std::uint32_t mask = 1; mask < (1u << (n - 1)); ++mask) {
    Sides sides(n, 0);
    std::vector<Cell> a;
    std::vector<Cell> b;
    for (std::size_t i = 0; i < n; ++i) {
      sides[i] = i > 0 && ((mask >> (i - 1)) & 1u) ? 1 : 0;
      (sides[i] == 0 ? a : b).push_back(cells[i]);
    }
    if (!cells_connected(a) || !cells_connected(b)) continue;
    const Expected e{split_with_a_north(a, b, true) || split_with_a_north(b, a, true),
                     split_with_a_north(a, b, false) || split_with_a_north(b, a, false)};
    if (e.rising || e.falling) cuts[sides] = e;
  }
  return cuts;
}

// The sides of a cut, read back from its pieces through their mapping to the original.
Sides sides_of(const Polyomino& shape, const TwoCut& cut) {
  Sides sides(shape.size(), 2);
  for (char side = 0; side < 2; ++side) {
    const CutPiece& piece = cut.pieces[static_cast<std::size_t>(side)];
    for (const Cell& c : piece.shape.cells()) {
      const Cell* original = shape.find(piece.to_original(c.pos));
      EXPECT_NE(original, nullptr);
      if (original == nullptr) continue;
      EXPECT_EQ(original->type, c.type);
      EXPECT_EQ(piece.to_piece(original->pos), c.pos);
      sides[static_cast<std::size_t>(original - shape.cells().data())] = side;
    }
  }
  return sides;
}

// Checks every cut against the brute force and the face pairs against the pieces.
void check_cuts(const Polyomino& shape) {
  const std::vector<TwoCut> cuts = monotone_two_cuts(shape);
  const std::map<Sides, Expected> expected = brute_force_cuts(shape);
  std::set<Sides> seen;
  for (const TwoCut& cut : cuts) {
    const Sides sides = sides_of(shape, cut);
    EXPECT_EQ(std::count(sides.begin(), sides.end(), 2), 0) << shape.to_ascii();
    EXPECT_EQ(sides[0], 0) << "pieces[0] holds the first cell\n" << shape.to_ascii();
    EXPECT_TRUE(seen.insert(sides).second) << "a cut listed twice\n" << shape.to_ascii();
    EXPECT_TRUE(cut.pieces[0].shape.is_connected());
    EXPECT_TRUE(cut.pieces[1].shape.is_connected());
    EXPECT_EQ(cut.pieces[0].shape.size() + cut.pieces[1].shape.size(), shape.size());
    const auto it = expected.find(sides);
    ASSERT_NE(it, expected.end()) << "not a monotone two-cut\n" << shape.to_ascii();
    EXPECT_EQ(cut.rising, it->second.rising) << shape.to_ascii();
    EXPECT_EQ(cut.falling, it->second.falling) << shape.to_ascii();

    // The face pairs are exactly the touching faces across the two sides, north–south first.
    std::set<FacePair> boundary;
    for (std::size_t i = 0; i < shape.size(); ++i) {
      if (sides[i] != 0) continue;
      for (const Face f : kAllFaces) {
        const Cell* n = shape.find(shape.cells()[i].pos.neighbour(f));
        if (n != nullptr && sides[static_cast<std::size_t>(n - shape.cells().data())] == 1) {
          boundary.insert(FacePair{CellFace{shape.cells()[i].pos, f}, CellFace{n->pos, opposite(f)}});
        }
      }
    }
    EXPECT_EQ(std::set<FacePair>(cut.face_pairs.begin(), cut.face_pairs.end()), boundary);
    EXPECT_EQ(cut.face_pairs.size(), boundary.size());
    EXPECT_TRUE(std::is_partitioned(cut.face_pairs.begin(), cut.face_pairs.end(),
                                    [](const FacePair& p) { return is_north_south(p.first.face); }));
  }
  EXPECT_EQ(cuts.size(), expected.size()) << shape.to_ascii();
}

TEST(MonotoneTwoCuts, HandCounts) {
  EXPECT_EQ(monotone_two_cuts(shape_from_rows({"R"})).size(), 0u);
  EXPECT_EQ(monotone_two_cuts(shape_from_rows({"RB"})).size(), 1u);
  EXPECT_EQ(monotone_two_cuts(shape_from_rows({"R", "R"})).size(), 1u);
  // L-tromino: either end comes off; the corner cannot (the ends would fall apart).
  EXPECT_EQ(monotone_two_cuts(shape_from_rows({"B.", "RB"})).size(), 2u);
  // 2x2: one horizontal and one vertical straight cut, and each corner by an L-shaped path.
  EXPECT_EQ(monotone_two_cuts(shape_from_rows({"BR", "RB"})).size(), 6u);
  // T-tetromino: each of the three arms; the centre alone would leave three pieces.
  EXPECT_EQ(monotone_two_cuts(shape_from_rows({"RBR", ".R."})).size(), 3u);
  for (const auto& rows : std::vector<std::vector<std::string>>{
           {"R"}, {"RB"}, {"R", "R"}, {"B.", "RB"}, {"BR", "RB"}, {"RBR", ".R."}}) {
    check_cuts(shape_from_rows(rows));
  }
}

TEST(MonotoneTwoCuts, DominoFacePairsAndPieces) {
  const Polyomino domino = shape_from_rows({"RB"});
  const auto cuts = monotone_two_cuts(domino);
  ASSERT_EQ(cuts.size(), 1u);
  EXPECT_EQ(cuts[0].pieces[0].shape, Polyomino::single(CubeType::kRed));
  EXPECT_EQ(cuts[0].pieces[1].shape, Polyomino::single(CubeType::kBlue));
  EXPECT_EQ(cuts[0].pieces[1].to_original({0, 0}), (GridPos{1, 0}));
  ASSERT_EQ(cuts[0].face_pairs.size(), 1u);
  EXPECT_EQ(cuts[0].face_pairs[0], (FacePair{{{0, 0}, Face::kEast}, {{1, 0}, Face::kWest}}));
  EXPECT_TRUE(cuts[0].rising);
  EXPECT_TRUE(cuts[0].falling);
}

TEST(MonotoneTwoCuts, CornerCutOfASquareIsAnLWithNorthSouthFirst) {
  const Polyomino square = shape_from_rows({"BR", "RB"});
  const auto cuts = monotone_two_cuts(square);
  const auto corner = std::find_if(cuts.begin(), cuts.end(), [](const TwoCut& c) {
    return c.pieces[1].shape.size() == 1 && c.pieces[1].to_original({0, 0}) == GridPos{1, 1};
  });
  ASSERT_NE(corner, cuts.end());
  // The north-east corner comes off along a path that goes down and then east: falling only.
  EXPECT_TRUE(corner->falling);
  EXPECT_FALSE(corner->rising);
  ASSERT_EQ(corner->face_pairs.size(), 2u);
  EXPECT_EQ(corner->face_pairs[0], (FacePair{{{1, 0}, Face::kNorth}, {{1, 1}, Face::kSouth}}));
  EXPECT_EQ(corner->face_pairs[1], (FacePair{{{0, 1}, Face::kEast}, {{1, 1}, Face::kWest}}));
}

TEST(MonotoneTwoCuts, CutsThatReverseDirectionAreLeftOut) {
  // The middle of the top row would need a path down, east and up again.
  const Polyomino slab = shape_from_rows({"RBR", "BRB"});
  for (const TwoCut& cut : monotone_two_cuts(slab)) {
    const bool middle_alone = cut.pieces[1].shape.size() == 1 && cut.pieces[1].to_original({0, 0}) == GridPos{1, 1};
    EXPECT_FALSE(middle_alone);
  }
  check_cuts(slab);
  // A U: its base cannot be cut off both arms at once (that would be three pieces), and no
  // staircase takes out the bottom of the bay alone.
  check_cuts(shape_from_rows({"R.R", "RBR"}));
}

TEST(MonotoneTwoCuts, RingsAreCutByStaircasesThroughTheHole) {
  const Polyomino ring = shape_from_rows({"RBR", "B.B", "RBR"});
  const auto cuts = monotone_two_cuts(ring);
  ASSERT_FALSE(cuts.empty());
  for (const TwoCut& cut : cuts) EXPECT_EQ(cut.face_pairs.size(), 2u) << "a ring is crossed twice";
  check_cuts(ring);
  check_cuts(shape_from_rows({"RBRB", "B..R", "R..B", "BRBR"}));
}

// Where this definition and the literature's implementation part: its cutting paths run along
// cube sides, so they cannot cross the open middle of a hole wider than one cube, and miss the two
// straight cuts of the 4x4 ring (the named shape O: 3010 graph nodes here, 3008 there; every other
// named shape agrees). The halves meet by a straight translation, arms tip to tip, so they stay.
TEST(MonotoneTwoCuts, AWideRingIsCutStraightAcrossItsHole) {
  const Polyomino ring = shape_from_rows({"RBRB", "B..R", "R..B", "BRBR"});
  const std::vector<TwoCut> cuts = monotone_two_cuts(ring);
  const auto has_cut_into = [&](const Polyomino& a, const Polyomino& b) {
    return std::any_of(cuts.begin(), cuts.end(), [&](const TwoCut& cut) {
      const Polyomino& p = cut.pieces[0].shape;
      const Polyomino& q = cut.pieces[1].shape;
      return (p == a && q == b) || (p == b && q == a);
    });
  };
  EXPECT_TRUE(has_cut_into(shape_from_rows({"RBRB", "B..R"}), shape_from_rows({"R..B", "BRBR"})));
  EXPECT_TRUE(has_cut_into(shape_from_rows({"RB", "B.", "R.", "BR"}), shape_from_rows({"RB", ".R", ".B", "BR"})));
}

// The other difference, the other way: the literature's paths may begin at any side of a cube,
// also inside a notch, so it cuts out a piece that sits in a notch of the rest and can only be
// slid in flat along a face under an overhang (here the blue cube at (1,1): below the overhang at
// (1,3), on the cube at (1,0)); its local planner has a failure for such caves. No staircase makes
// this cut, so the graph here never offers the join (6 of 60 random 8-12-cube targets have such
// cuts, and 0.3-1.4 % fewer nodes here for it).
TEST(MonotoneTwoCuts, ACubeInANotchIsNoCut) {
  const Polyomino notched = shape_from_rows({"RB", "R.", "RB", "RB"});
  for (const TwoCut& cut : monotone_two_cuts(notched)) {
    for (const CutPiece& piece : cut.pieces) {
      EXPECT_FALSE(piece.shape.size() == 1 && piece.to_original({0, 0}) == (GridPos{1, 1}));
    }
  }
  check_cuts(notched);
}

TEST(MonotoneTwoCuts, MatchBruteForceOnRandomShapes) {
  int shapes = 0;
  for (int n = 2; n <= 11; ++n) {
    for (std::uint64_t seed = 0; seed < 40; ++seed) {
      check_cuts(random_target(n, n / 2, seed));
      ++shapes;
    }
  }
  EXPECT_EQ(shapes, 400);
}

TEST(MonotoneTwoCuts, SameShapeSameCutsInTheSameOrder) {
  const Polyomino shape = random_target(10, 5, 7);
  const auto a = monotone_two_cuts(shape);
  const auto b = monotone_two_cuts(Polyomino(shape.cells()));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].face_pairs, b[i].face_pairs);
}

}  // namespace
}  // namespace mmc::planner
