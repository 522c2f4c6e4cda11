// The shared node event loop: ticks, heartbeats and stop signals.

#include <signal.h>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <mmc/heartbeat_t.hpp>

#include "core/error.hpp"
#include "tools/lab/lcm_bridge/subscription.hpp"
#include "tools/lab/node/node_bus.hpp"
#include "tools/lab/node/node_loop.hpp"

namespace mmc {
namespace {

TEST(NodeLoop, TicksPublishHeartbeatsAndStopsOnRequest) {
  node::StopSignal stop;
  lcm::LCM bus("memq://");
  lcm_bridge::Inbox<heartbeat_t> heartbeats(bus, "MMC_HEARTBEAT");
  node::NodeLoop loop(bus, stop, "test-node", 0.01);
  loop.set_status(heartbeat_t::STATUS_WARN, "warming up");
  int ticks = 0;
  loop.every(0.005, [&] {
    if (++ticks == 10) loop.request_stop();
  });
  EXPECT_EQ(loop.run(), 0);
  EXPECT_EQ(ticks, 10);
  // memq delivers on handle(): drain what the loop published.
  while (bus.handleTimeout(0) > 0) {
  }
  ASSERT_FALSE(heartbeats.empty());
  const heartbeat_t& hb = heartbeats.messages().front();
  EXPECT_EQ(hb.node, "test-node");
  EXPECT_EQ(hb.status, heartbeat_t::STATUS_WARN);
  EXPECT_EQ(hb.message, "warming up");
  EXPECT_GT(hb.utime, 1600000000000000);
  for (std::size_t i = 1; i < heartbeats.size(); ++i) {
    EXPECT_EQ(heartbeats.messages()[i].seq, heartbeats.messages()[i - 1].seq + 1);
  }
}

TEST(NodeLoop, ReturnsTheStopSignal) {
  node::StopSignal stop;
  lcm::LCM bus("memq://");
  node::NodeLoop loop(bus, stop, "test-node");
  loop.every(0.01, [] { raise(SIGTERM); });
  EXPECT_EQ(loop.run(), SIGTERM);
}

TEST(NodeBus, ALcmUrlThatCannotBeOpenedNamesTheNodeAndTheUrl) {
  try {
    node::NodeBus bus("mmc test", "nosuchprovider://nowhere");
    FAIL() << "opened LCM at an unknown provider";
  } catch (const UserError& e) {
    EXPECT_STREQ(e.what(), "mmc test: cannot open LCM at \"nosuchprovider://nowhere\"");
  }
  node::NodeBus bus("mmc test", "memq://");
  EXPECT_TRUE(bus.lcm().good());
  EXPECT_EQ(bus.stop().poll(), 0);
}

}  // namespace
}  // namespace mmc
