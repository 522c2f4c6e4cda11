#include "core/polyomino_multiset.hpp"

#include <unordered_set>

#include <gtest/gtest.h>

#include "tests/support/shapes.hpp"

namespace mmc {
namespace {

using testing::shape_from_rows;

TEST(PolyominoMultiset, CountsShapesRegardlessOfOrderOrPlace) {
  const Polyomino red = Polyomino::single(CubeType::kRed);
  const Polyomino domino = shape_from_rows({"RB"});
  PolyominoMultiset a({red, domino, red});
  PolyominoMultiset b({domino, red, red});
  EXPECT_EQ(a, b);
  EXPECT_EQ(a.hash(), b.hash());
  EXPECT_EQ(a.count(red), 2);
  EXPECT_EQ(a.count(domino), 1);
  EXPECT_EQ(a.total(), 3);
  EXPECT_EQ(a.cube_count(), 4u);
  EXPECT_EQ(a.entries().size(), 2u);
}

TEST(PolyominoMultiset, CountsMatterAndRemoveTakesOne) {
  const Polyomino red = Polyomino::single(CubeType::kRed);
  const Polyomino blue = Polyomino::single(CubeType::kBlue);
  PolyominoMultiset two_red({red, red});
  PolyominoMultiset one_red({red});
  EXPECT_NE(two_red, one_red);
  EXPECT_TRUE(two_red.remove(red));
  EXPECT_EQ(two_red, one_red);
  EXPECT_FALSE(two_red.remove(blue));
  EXPECT_TRUE(two_red.remove(red));
  EXPECT_EQ(two_red, PolyominoMultiset());
  EXPECT_FALSE(two_red.contains(red));
}

TEST(PolyominoMultiset, DifferentColouringsAreDifferentNodes) {
  PolyominoMultiset a({shape_from_rows({"RB"}), Polyomino::single(CubeType::kRed)});
  PolyominoMultiset b({shape_from_rows({"BR"}), Polyomino::single(CubeType::kRed)});
  EXPECT_NE(a, b);
  std::unordered_set<PolyominoMultiset> set = {a, b, a};
  EXPECT_EQ(set.size(), 2u);
}

}  // namespace
}  // namespace mmc
