#pragma once
// The lab clock: lab seconds that run `time_scale` times faster than wall-clock seconds, so a
// simulated table and the daemon that drives it can agree to run a plan faster than real
// time. With a real table the scale is 1 and lab time is wall time.

#include <chrono>

namespace mmc::lab {

class LabClock {
 public:
  /// Starts at lab time 0.
  explicit LabClock(double time_scale) : scale_(time_scale), start_(wall_seconds()) {}

  double time_scale() const { return scale_; }
  /// Lab seconds since the start.
  double now() const { return scale_ * (wall_seconds() - start_); }
  /// Sets the clock so that now() is `lab_time`: to slip behind when the lab cannot keep up.
  void reset_to(double lab_time) { start_ = wall_seconds() - lab_time / scale_; }

  static double wall_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }

 private:
  double scale_;
  double start_;  // wall seconds at lab time 0
};

}  // namespace mmc::lab
