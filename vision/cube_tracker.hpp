#pragma once
// Tracking each cube across frames with a constant-velocity α–β filter.
//
// Identity comes from the tags, so there is no data association: each cube has at most one
// track. Every frame each track is predicted to the frame time; a detection then corrects it
// unless it is an outlier: further from the prediction than the cube could have moved since its
// last accepted detection (max_speed·Δt plus a margin for detection noise), or turned further
// (likewise). Velocities are limited to max_speed and max_turn_rate. A track without an
// accepted detection keeps its prediction and counts a miss; after max_misses consecutive misses
// it is dropped, and the next detection starts a new track (so a cube moved by hand is found
// again after max_misses frames).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.hpp"
#include "vision/cube_poses.hpp"

namespace mmc::vision {

struct TrackerParams {
  int max_misses = 15;             // consecutive frames without a detection before dropping
  double max_speed = 0.05;         // m/s, the fastest a cube moves
  double max_turn_rate = 6.3;      // rad/s, the fastest a cube turns
  double gate_distance = 0.001;    // m, allowed on top of max_speed·dt
  double gate_angle = 0.35;        // rad, allowed on top of max_turn_rate·dt
  double position_gain = 0.7;      // α: weight of a detection against the prediction (0..1]
  double velocity_gain = 0.3;      // β: how fast the velocity follows the residuals (0..2)
  double quality_frames = 10.0;    // the quality averages over about this many frames
};

struct CubeTrack {
  int cube = 0;
  CubeType type = CubeType::kRed;
  Pose2 pose;
  Twist2 velocity;
  int age = 0;     // frames since the track started
  int misses = 0;  // consecutive frames without an accepted detection
  /// Exponential average of "detected in this frame" (1) or not (0) over ~quality_frames.
  double quality = 0.0;
  std::int64_t last_seen_utime = 0;  // frame time of the last accepted detection, µs
};

/// What is wrong with `params`, if anything.
std::optional<std::string> check(const TrackerParams& params);

/// What one update did.
struct TrackerUpdate {
  int started = 0;
  int outliers = 0;  // detections rejected by the gate
  int dropped = 0;
};

class CubeTracker {
 public:
  /// Throws mmc::UserError for parameters out of range.
  explicit CubeTracker(const TrackerParams& params);

  /// Advances every track to `utime` (µs) and folds in that frame's observations.
  TrackerUpdate update(std::int64_t utime, const std::vector<CubeObservation>& observations);
  /// The live tracks, by ascending cube index.
  const std::vector<CubeTrack>& tracks() const { return tracks_; }
  const TrackerParams& params() const { return params_; }

 private:
  bool accepts(const CubeTrack& predicted, const CubeObservation& seen, double unseen_s) const;
  void correct(CubeTrack& track, const CubeObservation& seen, double unseen_s) const;

  TrackerParams params_;
  std::vector<CubeTrack> tracks_;
  std::optional<std::int64_t> last_utime_;
};

}  // namespace mmc::vision
