// When the simulated table feels the lab's commands (tools/lab/sim_node/field_playout.hpp): at the
// lab time each is for, not when the bus delivers it, and never running past the latest.

#include "tools/lab/sim_node/field_playout.hpp"

#include <gtest/gtest.h>

namespace mmc::sim_node {
namespace {

FieldState at(double azimuth) { return {azimuth, Elevation::kNeutral}; }

TEST(FieldPlayout, ACommandForALabTimeAheadWaitsUntilTheTableGetsThere) {
  FieldPlayout playout;
  // The table is at 1.0 s: commands for 1.2 and 1.3 s wait, one for 0.9 s is due at once.
  EXPECT_FALSE(playout.receive(at(0.2), 1.2, 1.0, 50.0));
  EXPECT_FALSE(playout.receive(at(0.3), 1.3, 1.0, 50.0));
  const auto late = playout.receive(at(0.9), 0.9, 1.0, 50.0);
  ASSERT_TRUE(late && *late);
  EXPECT_EQ((*late)->azimuth, 0.9);
  EXPECT_EQ(playout.next_due(), 1.2);
  EXPECT_TRUE(playout.take_due(1.19).empty());
  const auto due = playout.take_due(1.25);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0]->azimuth, 0.2);
  EXPECT_EQ(playout.next_due(), 1.3);
  EXPECT_EQ(playout.take_due(2.0).size(), 1u);
  EXPECT_FALSE(playout.next_due());
}

TEST(FieldPlayout, TheTableRunsNoFurtherThanTheLatestCommandUntilCommandsStop) {
  FieldPlayout playout(0.5);
  EXPECT_FALSE(playout.hold_until(10.0));  // no command yet: nothing holds the table
  playout.receive(at(0.0), 2.0, 1.0, 10.0);
  EXPECT_EQ(playout.hold_until(10.1), 2.0);
  playout.receive(at(0.0), 1.5, 1.0, 10.2);  // an older lab time does not take the hold back
  EXPECT_EQ(playout.hold_until(10.3), 2.0);
  EXPECT_FALSE(playout.hold_until(10.6));  // the commander stopped: the table runs free
  // Commands without a lab time apply at once and hold nothing.
  FieldPlayout untimed;
  EXPECT_TRUE(untimed.receive(at(1.0), 0.0, 3.0, 10.0));
  EXPECT_FALSE(untimed.hold_until(10.0));
}

TEST(FieldPlayout, AnEarlierLabTimeReplacesTheCommandsWaitingForLaterOnes) {
  FieldPlayout playout;
  playout.receive(at(0.2), 1.2, 1.0, 0.0);
  playout.receive(at(0.4), 1.4, 1.0, 0.0);
  playout.receive(at(0.3), 1.3, 1.0, 0.0);  // the commander's word on 1.3 s and after
  const auto due = playout.take_due(5.0);
  ASSERT_EQ(due.size(), 2u);
  EXPECT_EQ(due[0]->azimuth, 0.2);
  EXPECT_EQ(due[1]->azimuth, 0.3);
  // A field the table cannot feel waits like any other, for the caller to count when due.
  playout.receive(std::nullopt, 6.0, 5.0, 0.0);
  const auto weak = playout.take_due(6.0);
  ASSERT_EQ(weak.size(), 1u);
  EXPECT_FALSE(weak[0]);
}

}  // namespace
}  // namespace mmc::sim_node
