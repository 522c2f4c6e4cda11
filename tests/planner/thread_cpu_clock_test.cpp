// The per-thread CPU clock behind planning_cpu_s (planner/thread_cpu_clock.hpp): it counts the
// calling thread's work only — not its sleep, not other threads' work.

#include "planner/thread_cpu_clock.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>

#include <gtest/gtest.h>

namespace mmc::planner {
namespace {

// Spins until this thread's CPU clock has advanced by `seconds`; returns a value so the loop
// is not optimised away.
double spin_for_cpu(double seconds) {
  const double start = thread_cpu_seconds();
  double x = 1.0;
  while (thread_cpu_seconds() - start < seconds) {
    for (int i = 0; i < 1000; ++i) x = std::sqrt(x + 1.0);
  }
  return x;
}

TEST(ThreadCpuClock, AdvancesWithWorkAndNeverGoesBack) {
  const double a = thread_cpu_seconds();
  EXPECT_GE(a, 0.0);
  EXPECT_GT(spin_for_cpu(0.05), 1.0);
  const double b = thread_cpu_seconds();
  EXPECT_GE(b - a, 0.05);
  EXPECT_GE(thread_cpu_seconds(), b);
}

TEST(ThreadCpuClock, SleepingCostsAlmostNothing) {
  const double before = thread_cpu_seconds();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  // Waking up costs microseconds; a clock that counted wall time would show 0.2 s.
  EXPECT_LT(thread_cpu_seconds() - before, 0.1);
}

TEST(ThreadCpuClock, CountsOnlyTheCallingThread) {
  const double before = thread_cpu_seconds();
  std::atomic<double> worker_cpu{0.0};
  std::thread worker([&] {
    const double start = thread_cpu_seconds();
    spin_for_cpu(0.2);
    worker_cpu = thread_cpu_seconds() - start;
  });
  worker.join();  // this thread blocks meanwhile
  EXPECT_GE(worker_cpu.load(), 0.2);
  EXPECT_LT(thread_cpu_seconds() - before, 0.1);
}

}  // namespace
}  // namespace mmc::planner
