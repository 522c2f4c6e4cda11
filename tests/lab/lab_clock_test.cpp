// The lab clock: free-running at its time scale, or following a simulated table its lead
// ahead of it, never backwards.

#include "tools/lab/config/lab_clock.hpp"

#include <gtest/gtest.h>

namespace mmc::lab {
namespace {

TEST(LabClock, FollowsTheTableItsLeadAheadAndNeverBackwards) {
  LabClock clock(3.0, 0.05);
  const double free = clock.now();
  EXPECT_GE(free, 0.0);
  clock.follow(10.0);
  // However long the table stays silent, the lab stays its lead ahead of it.
  for (int k = 0; k < 100000; ++k) ASSERT_EQ(clock.now(), 10.05);
  // A report behind the time the clock gave does not take it back: commands for lab times
  // must not repeat.
  clock.follow(9.0);
  EXPECT_EQ(clock.now(), 10.05);
  // The table moving on takes the clock on.
  clock.follow(12.0);
  EXPECT_EQ(clock.now(), 12.05);
}

TEST(LabClock, ResetMovesAFreeClock) {
  LabClock clock(2.0);
  clock.reset_to(100.0);
  const double a = clock.now();
  const double b = clock.now();
  EXPECT_GE(a, 100.0);
  EXPECT_GE(b, a);  // it runs on
}

}  // namespace
}  // namespace mmc::lab
