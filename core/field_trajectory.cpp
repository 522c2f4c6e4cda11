#include "core/field_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/overloaded.hpp"

namespace mmc {
namespace {

class Builder {
 public:
  Builder(FieldState start, const TrajectoryOptions& options) : field_(start), options_(options) {
    samples_.push_back({0.0, field_, 0});
  }

  void set_motion(std::size_t index) { motion_ = index; }

  void elevation(Elevation e) {
    field_.elevation = e;
    samples_.push_back({time_at(tick_), field_, motion_});
  }

  void turn(double angle) {
    const double duration = std::abs(angle) / options_.max_angular_speed;
    hold_while(duration, angle);
  }

  void hold(double seconds) { hold_while(seconds, 0.0); }

  std::vector<FieldSample> take() && { return std::move(samples_); }

 private:
  // Advances the whole periods that cover `seconds`, one sample each, turning by `angle`.
  void hold_while(double seconds, double angle) {
    const std::int64_t periods = whole_periods(seconds, options_.sample_rate);
    const double a0 = field_.azimuth;
    for (std::int64_t k = 1; k <= periods; ++k) {
      field_.azimuth = a0 + angle * (static_cast<double>(k) / static_cast<double>(periods));
      samples_.push_back({time_at(tick_ + k), field_, motion_});
    }
    tick_ += periods;
  }

  double time_at(std::int64_t tick) const { return static_cast<double>(tick) / options_.sample_rate; }

  FieldState field_;
  TrajectoryOptions options_;
  std::int64_t tick_ = 0;  // periods since the start
  std::size_t motion_ = 0;
  std::vector<FieldSample> samples_;
};

}  // namespace

std::int64_t whole_periods(double seconds, double rate) {
  if (!(seconds > 0.0)) return 0;
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(seconds * rate - 1e-6)));
}

std::int64_t FieldTrajectory::periods() const { return std::llround(duration() * sample_rate_); }

FieldState FieldTrajectory::during_period(std::int64_t k) const {
  const double rate = sample_rate_;
  FieldState field = at(static_cast<double>(k + 1) / rate);
  field.elevation = at((static_cast<double>(k) + 0.5) / rate).elevation;
  return field;
}

FieldState FieldTrajectory::at(double t) const {
  if (samples_.empty()) return {};
  // Last sample at or before t.
  const auto after = std::upper_bound(samples_.begin(), samples_.end(), t,
                                      [](double time, const FieldSample& s) { return time < s.time; });
  if (after == samples_.begin()) return samples_.front().field;
  const FieldSample& prev = *(after - 1);
  if (after == samples_.end()) return prev.field;
  const double span = after->time - prev.time;
  const double f = span > 0.0 ? (t - prev.time) / span : 0.0;
  return {prev.field.azimuth + f * (after->field.azimuth - prev.field.azimuth),
          prev.field.elevation};
}

FieldTrajectory expand(const std::vector<Motion>& motions, FieldState start,
                       const TrajectoryOptions& options) {
  if (!(options.max_angular_speed > 0.0) || !(options.sample_rate > 0.0)) {
    throw std::invalid_argument("expand: angular speed limit and sample rate must be positive");
  }
  Builder b(start, options);
  for (std::size_t i = 0; i < motions.size(); ++i) {
    b.set_motion(i);
    std::visit(Overloaded{
                   [&](const Rotate& r) { b.turn(r.angle); },
                   [&](const PivotWalk& w) {
                     for (int c = 0; c < w.cycles; ++c) {
                       b.elevation(Elevation::kSouthUp);
                       b.turn(-0.5 * w.alpha);
                       b.elevation(Elevation::kNorthUp);
                       b.turn(w.alpha);
                       b.elevation(Elevation::kSouthUp);
                       b.turn(-0.5 * w.alpha);
                       b.elevation(Elevation::kNeutral);
                     }
                   },
                   [&](const Wait& w) { b.hold(w.seconds); },
                   [&](const SetElevation& e) { b.elevation(e.elevation); },
               },
               motions[i]);
  }
  return FieldTrajectory(std::move(b).take(), options.sample_rate);
}

FieldState final_field(const std::vector<Motion>& motions, FieldState start) {
  FieldState field = start;
  for (const Motion& m : motions) {
    if (const auto* r = std::get_if<Rotate>(&m)) field.azimuth += r->angle;
    if (const auto* e = std::get_if<SetElevation>(&m)) field.elevation = e->elevation;
    if (std::holds_alternative<PivotWalk>(m)) field.elevation = Elevation::kNeutral;
  }
  return field;
}

}  // namespace mmc
