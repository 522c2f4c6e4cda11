#pragma once
// Field trajectories: motions expanded into timed samples of (azimuth, elevation).
//
// The same trajectory drives the simulator and the coils. Between two samples the azimuth
// moves linearly and the elevation is that of the earlier sample; an elevation change is a
// sample at the same time as the one before it. Rotations never exceed the angular speed
// limit.
//
// Samples lie on a grid: every sample time is a whole number of sample periods, and every
// turn or hold lasts a whole number of periods (rounded up, so a turn is never faster than the
// limit). With one period per simulator step, a trajectory is played step by step without
// interpolation, and expanding motions one at a time gives the very samples that expanding them
// together gives: a plan replays exactly however its motions are grouped.
//
// A pivot-walking cycle with angle α is, from neutral (docs/architecture.md, "Frames and conventions"): south-up, turn −α/2;
// north-up, turn +α; south-up, turn −α/2; neutral. Its azimuth ends where it started.

#include <cstddef>
#include <cstdint>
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

/// Whole sample periods that cover `seconds` (0 for none): ceil(seconds·rate), forgiving the
/// rounding of a time that is already a whole number of periods.
std::int64_t whole_periods(double seconds, double rate);

class FieldTrajectory {
 public:
  FieldTrajectory() = default;
  FieldTrajectory(std::vector<FieldSample> samples, double sample_rate)
      : samples_(std::move(samples)), sample_rate_(sample_rate) {}

  const std::vector<FieldSample>& samples() const { return samples_; }
  bool empty() const { return samples_.empty(); }
  double sample_rate() const { return sample_rate_; }  // Hz: samples lie on its grid
  double duration() const { return samples_.empty() ? 0.0 : samples_.back().time; }
  /// Sample periods from the first sample to the last.
  std::int64_t periods() const;
  /// The field at time t (clamped to the trajectory's span).
  FieldState at(double t) const;
  /// The field during period k (k = 0 is the first): the azimuth it ends with, and the
  /// elevation that holds within it.
  FieldState during_period(std::int64_t k) const;

 private:
  std::vector<FieldSample> samples_;
  double sample_rate_ = 60.0;
};

/// Expands `motions` from the field `start`. Throws std::invalid_argument for a non-positive
/// speed limit or sample rate.
FieldTrajectory expand(const std::vector<Motion>& motions, FieldState start,
                       const TrajectoryOptions& options = {});

/// The field after `motions`, without expanding them.
FieldState final_field(const std::vector<Motion>& motions, FieldState start);

}  // namespace mmc
