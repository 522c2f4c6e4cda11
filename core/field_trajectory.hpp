#pragma once
// Field trajectories: motions expanded into timed samples of (azimuth, elevation).
//
// The same trajectory drives the simulator and the coils. Between two samples the azimuth
// moves linearly and the elevation is that of the earlier sample; an elevation change is a
// sample at the same time as the one before it. Rotations never exceed the angular speed
// limit, and consecutive samples are at most one sample period apart.
//
// A pivot-walking cycle with angle α is, from neutral (ARCHITECTURE §3): south-up, turn −α/2;
// north-up, turn +α; south-up, turn −α/2; neutral. Its azimuth ends where it started.

#include <cstddef>
#include <vector>

#include "core/configuration.hpp"
#include "core/motion.hpp"

namespace mmc {

struct FieldSample {
  double time = 0.0;       // s from the start of the trajectory
  FieldState field;
  std::size_t motion = 0;  // index of the motion this sample belongs to
  bool operator==(const FieldSample&) const = default;
};

struct TrajectoryOptions {
  double max_angular_speed = kPi / 8.0;  // rad/s, the literature's value
  double sample_rate = 60.0;             // Hz
};

class FieldTrajectory {
 public:
  FieldTrajectory() = default;
  explicit FieldTrajectory(std::vector<FieldSample> samples) : samples_(std::move(samples)) {}

  const std::vector<FieldSample>& samples() const { return samples_; }
  bool empty() const { return samples_.empty(); }
  double duration() const { return samples_.empty() ? 0.0 : samples_.back().time; }
  /// The field at time t (clamped to the trajectory's span).
  FieldState at(double t) const;

 private:
  std::vector<FieldSample> samples_;
};

/// Expands `motions` from the field `start`. Throws std::invalid_argument for a non-positive
/// speed limit or sample rate.
FieldTrajectory expand(const std::vector<Motion>& motions, FieldState start,
                       const TrajectoryOptions& options = {});

/// The field after `motions`, without expanding them.
FieldState final_field(const std::vector<Motion>& motions, FieldState start);

}  // namespace mmc
