// Two processes talk over UDP multicast LCM inside a private network namespace.

#include <unistd.h>

#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "tests/support/private_network.hpp"
#include "tests/support/subprocess.hpp"

namespace mmc {
namespace {

TEST(LcmMultiProcess, PublisherAndSubscriberOverUdpMulticast) {
  const auto run = testing::run_in_private_network([] {
    testing::ChildProcess receiver({MMC_LCM_PROBE, "receive", testing::kTestLcmUrl, "MMC_TEST", "5000"});
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const auto sent = testing::run_process({MMC_LCM_PROBE, "send", testing::kTestLcmUrl, "MMC_TEST", "100"});
    const int received = receiver.stop(0, 10.0);  // signal 0: only wait for it to finish
    return sent.exit_code == 0 && received == 0 ? 0 : 1;
  });
  if (run.skipped) {
    if (geteuid() == 0) FAIL() << "cannot make a private network namespace as root: " << *run.skipped;
    GTEST_SKIP() << "private network namespace not permitted here: " << *run.skipped;
  }
  EXPECT_EQ(run.exit_code, 0) << "the receiver did not get the publisher's heartbeats";
}

}  // namespace
}  // namespace mmc
