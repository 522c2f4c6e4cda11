#pragma once
// The lab clock: lab seconds that run `time_scale` times faster than wall-clock seconds, so a
// simulated table and the daemon that drives it can agree to run a plan faster than real
// time. With a real table the scale is 1 and lab time is wall time.
//
// A clock that follows a simulated table (MMC_LAB_CLOCK) is `lead` lab seconds ahead of the
// table's last report. Commands for a lab time the table has not reached wait at the table
// until it gets there, and the table runs no further than the latest (tools/lab/sim_node/
// field_playout.hpp): so the table feels each command at the lab time it is for, a commander
// `lead` ahead keeps it fed at its own pace, and when the table slows down (a loaded machine)
// the lab's time slows with it. (A clock that ran from the table's report at the time scale
// would lead by only the bus's latency, and the table, waiting for it, would crawl.) The clock
// never runs backwards, also when a report comes in behind the time it had already reached.

#include <algorithm>
#include <chrono>
#include <optional>

namespace mmc::lab {

class LabClock {
 public:
  /// Starts at lab time 0.
  explicit LabClock(double time_scale, double lead = 0.1) : scale_(time_scale), lead_(lead), start_(wall_seconds()) {}

  double time_scale() const { return scale_; }
  /// Lab seconds since the start.
  double now() const {
    if (!table_) return scale_ * (wall_seconds() - start_);
    latest_ = std::max(latest_, *table_ + lead_);
    return latest_;
  }
  /// Sets the clock so that now() is `lab_time`: to slip behind when the lab cannot keep up.
  void reset_to(double lab_time) {
    start_ = wall_seconds() - lab_time / scale_;
    latest_ = lab_time;
  }
  /// The table reports it is at `lab_time`: from now on the clock follows the table.
  void follow(double lab_time) { table_ = lab_time; }

  static double wall_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }

 private:
  double scale_;
  double lead_;
  double start_;  // wall seconds at lab time 0
  std::optional<double> table_;  // the table's last reported lab time
  mutable double latest_ = 0.0;  // the latest time now() gave while following: it never goes below
};

}  // namespace mmc::lab
