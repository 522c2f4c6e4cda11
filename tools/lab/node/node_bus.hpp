#pragma once
// What every LCM node starts with, in the one order that works: SIGINT and SIGTERM blocked
// (StopSignal) before LCM starts its threads, which inherit the mask — a thread started first
// could take the signal, and the node would never see its stop — then LCM opened, or a
// UserError naming the node and the URL. Members are built in declaration order, so the type
// keeps the order that a comment at every call site used to.
//
//   mmc::node::NodeBus bus("coil-driver", url);
//   mmc::node::NodeLoop loop(bus.lcm(), bus.stop(), "coil-driver");

#include <string>
#include <string_view>

#include <lcm/lcm-cpp.hpp>

#include "tools/lab/node/stop_signal.hpp"

namespace mmc::node {

class NodeBus {
 public:
  /// `who` starts the error message ("mmcd", "mmc record", ...). Throws UserError when LCM
  /// cannot be opened at `url`.
  NodeBus(std::string_view who, const std::string& url);
  NodeBus(const NodeBus&) = delete;
  NodeBus& operator=(const NodeBus&) = delete;

  StopSignal& stop() { return stop_; }
  lcm::LCM& lcm() { return lcm_; }

 private:
  StopSignal stop_;  // first: see above
  lcm::LCM lcm_;
};

}  // namespace mmc::node
