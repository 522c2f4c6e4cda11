#pragma once
// SIGINT and SIGTERM as a readable file descriptor, so a node's event loop sees a stop request
// like any other event and can ramp hardware down before it exits.
//
// Construct it first in main, before any thread starts (LCM starts threads): it blocks the two
// signals for the calling thread, and threads created later inherit that mask. Destruction
// restores the previous mask.

#include <signal.h>

namespace mmc::node {

class StopSignal {
 public:
  StopSignal();
  ~StopSignal();
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  /// Becomes readable when SIGINT or SIGTERM arrives.
  int fd() const { return fd_; }
  /// Reads a pending signal without blocking; returns its number, or 0 when none is pending.
  int poll();

 private:
  int fd_ = -1;
  sigset_t previous_{};
};

}  // namespace mmc::node
