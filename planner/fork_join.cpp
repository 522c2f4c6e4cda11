#include "planner/fork_join.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "planner/thread_cpu_clock.hpp"

namespace mmc::planner {

double fork_join(std::size_t count, int jobs, const std::function<void(std::size_t)>& body) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;  // guards failure and helper_cpu
  std::exception_ptr failure;
  double helper_cpu = 0.0;
  const auto work = [&] {
    while (!stop) {
      const std::size_t i = next++;
      if (i >= count) return;
      try {
        body(i);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        stop = true;
      }
    }
  };
  const auto helpers = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, jobs)), count);
  {
    std::vector<std::jthread> threads;
    for (std::size_t t = 1; t < helpers; ++t) {
      threads.emplace_back([&] {
        const double cpu = thread_cpu_seconds();
        work();
        const std::lock_guard lock(mutex);
        helper_cpu += thread_cpu_seconds() - cpu;
      });
    }
    work();
  }  // joins every helper, also when the caller's share threw
  if (failure) std::rethrow_exception(failure);
  return helper_cpu;
}

}  // namespace mmc::planner
