// The lab clock: free-running at its time scale, or following a simulated table and never
// running more than its lead ahead of it.

#include "tools/lab/lab_clock.hpp"

#include <gtest/gtest.h>

namespace mmc::lab {
namespace {

TEST(LabClock, FollowsTheTableAndNeverRunsMoreThanItsLeadAhead) {
  LabClock clock(3.0, 0.05);
  const double free = clock.now();
  EXPECT_GE(free, 0.0);
  clock.follow(10.0);
  // However long the table stays silent, the lab waits for it within the lead.
  for (int k = 0; k < 100000; ++k) {
    const double t = clock.now();
    ASSERT_GE(t, 10.0);
    ASSERT_LE(t, 10.05);
  }
  // A table that slipped back (it could not keep up) takes the clock back with it.
  clock.follow(9.0);
  EXPECT_LE(clock.now(), 9.05);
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
