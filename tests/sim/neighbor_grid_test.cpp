#include "sim/neighbor_grid.hpp"

#include <random>

#include <gtest/gtest.h>

namespace mmc::sim {
namespace {

TEST(NeighborGrid, FindsExactlyThePairsThatBruteForceFinds) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  NeighborGrid grid(50.0, 30.0, 5.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Vec2> p;
    for (int i = 0; i < 60; ++i) p.push_back({u(rng) * 50.0, u(rng) * 30.0});
    p.push_back({-1.0, 31.0});  // outside: clamped into a border cell, still paired correctly
    std::vector<std::pair<int, int>> expected;
    for (int i = 0; i < static_cast<int>(p.size()); ++i) {
      for (int j = i + 1; j < static_cast<int>(p.size()); ++j) {
        if ((p[static_cast<std::size_t>(i)] - p[static_cast<std::size_t>(j)]).norm() < 5.0) expected.emplace_back(i, j);
      }
    }
    std::vector<std::pair<int, int>> found;
    grid.find_pairs(p, found);
    EXPECT_EQ(found, expected);
  }
}

}  // namespace
}  // namespace mmc::sim
