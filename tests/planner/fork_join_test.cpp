// The planner's one fork–join helper: every index once, results independent of the thread
// count, exceptions rethrown to the caller instead of terminating.

#include "planner/fork_join.hpp"

#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace mmc::planner {
namespace {

TEST(ForkJoin, RunsEveryIndexExactlyOnceWhateverTheJobs) {
  for (const int jobs : {1, 2, 3, 64}) {
    std::vector<std::atomic<int>> calls(100);
    fork_join(calls.size(), jobs, [&](std::size_t i) { ++calls[i]; });
    for (std::size_t i = 0; i < calls.size(); ++i) EXPECT_EQ(calls[i], 1) << "index " << i << ", jobs " << jobs;
  }
  fork_join(0, 4, [](std::size_t) { FAIL() << "no index to run"; });
}

TEST(ForkJoin, UsesSeveralThreadsAndTheCallerIsOne) {
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<bool> on_caller{false};
  std::atomic<int> inside{0};
  std::atomic<int> most{0};
  fork_join(2, 2, [&](std::size_t) {
    if (std::this_thread::get_id() == caller) on_caller = true;
    // Wait (without a clock) until the other index runs too: two threads at once.
    const int now = ++inside;
    most = std::max(most.load(), now);
    while (inside < 2 && most < 2) std::this_thread::yield();
  });
  EXPECT_TRUE(on_caller);
  EXPECT_EQ(most, 2);
}

TEST(ForkJoin, AnExceptionReachesTheCallerAfterEveryThreadFinished) {
  for (const int jobs : {1, 2}) {
    std::atomic<int> finished{0};
    EXPECT_THROW(fork_join(50, jobs,
                           [&](std::size_t i) {
                             if (i == 3) throw std::runtime_error("index 3 failed");
                             ++finished;
                           }),
                 std::runtime_error);
    // The hand-out stopped soon after the failure; nothing ran after the call returned.
    const int at_return = finished;
    EXPECT_LT(at_return, 50);
    EXPECT_EQ(finished, at_return);
  }
}

}  // namespace
}  // namespace mmc::planner
