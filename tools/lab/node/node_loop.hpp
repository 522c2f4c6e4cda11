#pragma once
// The event loop of an LCM node: incoming messages, periodic work, a heartbeat on
// MMC_HEARTBEAT, and a clean stop on SIGINT/SIGTERM.
//
//   mmc::node::NodeBus bus("coil-driver", url);   // tools/lab/node/node_bus.hpp: signals, then LCM
//   mmc::node::NodeLoop loop(bus.lcm(), bus.stop(), "coil-driver");
//   mmc::lcm_bridge::Subscription<mmc::field_cmd_t> sub(bus.lcm(), "MMC_FIELD_CMD", on_command);
//   loop.every(0.01, [&] { driver.tick(); });
//   int signal = loop.run();              // returns when stopped
//   ... ramp down, publish a last status ...
//
// Everything runs on the calling thread: handlers and ticks never race each other.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "tools/lab/node/stop_signal.hpp"

namespace mmc::node {

/// Microseconds since the Unix epoch (the `utime` of every message).
std::int64_t now_utime();

/// A per-channel message counter (the `seq` of every message).
class Sequence {
 public:
  std::int64_t next() { return value_++; }

 private:
  std::int64_t value_ = 0;
};

class NodeLoop {
 public:
  NodeLoop(lcm::LCM& lcm, StopSignal& stop, std::string node_name, double heartbeat_period_s = 1.0);

  /// Calls `tick` about every `period_s` seconds of wall time while running.
  void every(double period_s, std::function<void()> tick);
  /// Runs until a stop signal or request_stop(); returns the signal number, or 0.
  int run();
  /// Ends run() after the current callback.
  void request_stop() { stop_requested_ = true; }
  /// The status the heartbeat reports (heartbeat_t::STATUS_*).
  void set_status(std::int8_t status, std::string message);

 private:
  struct Timer {
    double period_s;
    double next_s;
    std::function<void()> tick;
  };
  void publish_heartbeat();

  lcm::LCM& lcm_;
  StopSignal& stop_;
  std::string name_;
  std::vector<Timer> timers_;
  bool stop_requested_ = false;
  std::int8_t status_ = 0;
  std::string message_;
  Sequence heartbeat_seq_;
};

}  // namespace mmc::node
