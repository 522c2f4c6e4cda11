#pragma once
// What a real overhead camera gets wrong, applied to the simulated table's frames: every cube
// seen a little off its true place (Gaussian pose noise), tags missed now and then (dropped
// detections), and frames that show the table as it was a moment ago (latency).

#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "core/configuration.hpp"
#include "tools/lab/config/lab_config.hpp"

namespace mmc::sim_node {

/// One frame's worth of what the camera sees.
struct SeenTable {
  Configuration config;      // the cubes where the camera sees them
  std::vector<bool> hidden;  // per cube: its tag is missing from this frame
  double time = 0.0;         // lab time of the state the frame shows
};

class CameraErrors {
 public:
  explicit CameraErrors(const lab::CameraErrors& errors);

  /// Whether frames show the past: then record() wants every step's state.
  bool has_latency() const { return errors_.latency > 0.0; }
  /// The table at lab time `time`, after every step when has_latency().
  void record(double time, const Configuration& table);
  /// What a frame sent at lab time `now` shows, with noise and misses drawn for this frame: the
  /// table `now` as given, or with latency the recorded state `latency` before `now` (the
  /// oldest kept, early in the run).
  SeenTable frame(double now, const Configuration& table);

 private:
  lab::CameraErrors errors_;
  std::mt19937_64 rng_;  // drawn through planner/portable_random.hpp: the same frames everywhere
  std::deque<std::pair<double, Configuration>> history_;  // (lab time, state), oldest first
};

}  // namespace mmc::sim_node
