#include "tools/lab/node/node_loop.hpp"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <mmc/heartbeat_t.hpp>

namespace mmc::node {
namespace {

double steady_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

std::int64_t now_utime() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

NodeLoop::NodeLoop(lcm::LCM& lcm, StopSignal& stop, std::string node_name, double heartbeat_period_s)
    : lcm_(lcm), stop_(stop), name_(std::move(node_name)) {
  every(heartbeat_period_s, [this] { publish_heartbeat(); });
}

void NodeLoop::every(double period_s, std::function<void()> tick) {
  timers_.push_back({period_s, steady_seconds(), std::move(tick)});
}

void NodeLoop::set_status(std::int8_t status, std::string message) {
  status_ = status;
  message_ = std::move(message);
}

void NodeLoop::publish_heartbeat() {
  heartbeat_t hb;
  hb.utime = now_utime();
  hb.seq = heartbeat_seq_.next();
  hb.node = name_;
  hb.pid = static_cast<std::int32_t>(getpid());
  hb.status = status_;
  hb.message = message_;
  lcm_.publish("MMC_HEARTBEAT", &hb);
}

namespace {
constexpr int kMaxMessagesPerTurn = 256;
}  // namespace

int NodeLoop::run() {
  while (!stop_requested_) {
    const double now = steady_seconds();
    double next = now + 1.0;
    for (Timer& t : timers_) {
      if (t.next_s <= now) {
        t.tick();
        // Skip missed periods instead of bursting to catch up.
        t.next_s = std::max(t.next_s + t.period_s, now);
      }
      next = std::min(next, t.next_s);
    }
    if (stop_requested_) break;
    pollfd fds[2] = {{lcm_.getFileno(), POLLIN, 0}, {stop_.fd(), POLLIN, 0}};
    const int wait_ms = static_cast<int>(std::ceil(std::max(0.0, next - steady_seconds()) * 1000.0));
    if (poll(fds, 2, wait_ms) < 0) continue;
    if (fds[1].revents & POLLIN) {
      if (const int signal = stop_.poll()) return signal;
    }
    if (fds[0].revents & POLLIN) {
      // Everything waiting, not one message a turn: a node the machine slows down catches up
      // on its messages instead of falling ever further behind them. Bounded, so timers run.
      lcm_.handle();
      for (int k = 1; k < kMaxMessagesPerTurn && lcm_.handleTimeout(0) > 0; ++k) {
      }
    }
  }
  return 0;
}

}  // namespace mmc::node
