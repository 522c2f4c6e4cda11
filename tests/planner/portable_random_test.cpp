// Portable uniform draws: in range, uniform, and the same numbers on every standard library.

#include "planner/portable_random.hpp"

#include <array>
#include <cmath>

#include <gtest/gtest.h>

namespace mmc::planner {
namespace {

TEST(PortableRandom, EngineIsTheStandardOne) {
  // The C++ standard fixes the 10000th output of a default-constructed std::mt19937_64.
  std::mt19937_64 rng;
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ULL);
}

TEST(PortableRandom, IndexIsInRangeAndUniform) {
  std::mt19937_64 rng(7);
  constexpr int kBins = 6;
  constexpr int kDraws = 60000;
  std::array<int, kBins> counts{};
  for (int i = 0; i < kDraws; ++i) ++counts[uniform_index(rng, kBins)];
  // Each bin expects 10000 with standard deviation ≈ 91; 6σ bounds.
  for (const int c : counts) EXPECT_NEAR(c, kDraws / kBins, 550);
  EXPECT_EQ(uniform_index(rng, 1), 0u);
}

TEST(PortableRandom, UnitAndRealDraws) {
  std::mt19937_64 rng(11);
  double sum = 0.0;
  constexpr int kDraws = 20000;
  for (int i = 0; i < kDraws; ++i) {
    const double u = uniform_unit(rng);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    const double r = uniform_real(rng, -2.0, 3.0);
    ASSERT_GE(r, -2.0);
    ASSERT_LE(r, 3.0);
  }
  // Mean 0.5, standard deviation of the mean ≈ 0.002; 6σ bound.
  EXPECT_NEAR(sum / kDraws, 0.5, 0.012);
}

TEST(PortableRandom, PinnedDraws) {
  // Recorded from this implementation: the same on every standard library and platform.
  std::mt19937_64 rng(2024);
  EXPECT_EQ(uniform_index(rng, 1000), 974u);
  EXPECT_EQ(uniform_unit(rng), 0x1.96e50634f5cdbp-1);
}

}  // namespace
}  // namespace mmc::planner
