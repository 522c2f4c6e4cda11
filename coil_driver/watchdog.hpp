#pragma once
// A latching watchdog on explicit time (seconds on any monotonic clock).
//
// It arms on the first feed — a system that was never commanded has nothing to guard — and
// trips when `timeout` passes without a feed. A trip latches: later feeds do not clear it,
// only reset(), which also disarms it until the next feed.

namespace mmc::coil {

class Watchdog {
 public:
  explicit Watchdog(double timeout_s) : timeout_(timeout_s) {}

  void feed(double now) {
    armed_ = true;
    last_feed_ = now;
  }
  /// Trips (and latches) when armed and starved past the timeout; returns tripped().
  bool check(double now) {
    if (armed_ && now - last_feed_ > timeout_) tripped_ = true;
    return tripped_;
  }
  bool tripped() const { return tripped_; }
  void reset() {
    tripped_ = false;
    armed_ = false;
  }

 private:
  double timeout_;
  bool armed_ = false;
  bool tripped_ = false;
  double last_feed_ = 0.0;
};

}  // namespace mmc::coil
