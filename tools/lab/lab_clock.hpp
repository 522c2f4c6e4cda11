#pragma once
// The lab clock: lab seconds that run `time_scale` times faster than wall-clock seconds, so a
// simulated table and the daemon that drives it can agree to run a plan faster than real
// time. With a real table the scale is 1 and lab time is wall time.
//
// A clock that follows a simulated table (MMC_LAB_CLOCK) runs from the table's last reported
// time at the time scale, but never more than `max_lead` lab seconds past it: when the table
// slows down (a loaded machine), the lab's time slows with it. Commands for a lab time the
// table has not reached wait at the table until it gets there (tools/sim_node), so the lead
// only keeps the table fed. The clock never runs backwards, also when a reading comes in
// behind the time it had already reached.

#include <algorithm>
#include <chrono>
#include <optional>

namespace mmc::lab {

class LabClock {
 public:
  /// Starts at lab time 0.
  explicit LabClock(double time_scale, double max_lead = 0.1) : scale_(time_scale), max_lead_(max_lead), start_(wall_seconds()) {}

  double time_scale() const { return scale_; }
  /// Lab seconds since the start.
  double now() const {
    if (!table_) return scale_ * (wall_seconds() - start_);
    latest_ = std::max(latest_, table_->time + std::clamp(scale_ * (wall_seconds() - table_->wall), 0.0, max_lead_));
    return latest_;
  }
  /// Sets the clock so that now() is `lab_time`: to slip behind when the lab cannot keep up.
  void reset_to(double lab_time) {
    start_ = wall_seconds() - lab_time / scale_;
    latest_ = lab_time;
  }
  /// The table reports it is at `lab_time`: from now on the clock follows the table.
  void follow(double lab_time) { table_ = Reading{lab_time, wall_seconds()}; }

  static double wall_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }

 private:
  struct Reading {
    double time = 0.0;  // lab s
    double wall = 0.0;  // wall s when it came
  };
  double scale_;
  double max_lead_;
  double start_;  // wall seconds at lab time 0
  std::optional<Reading> table_;
  mutable double latest_ = 0.0;  // the latest time now() gave while following: it never goes below
};

}  // namespace mmc::lab
