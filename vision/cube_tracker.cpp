#include "vision/cube_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/error.hpp"

namespace mmc::vision {
namespace {

// Below this frame interval (s) residuals say nothing about velocity.
constexpr double kMinVelocityDt = 1e-4;

// Frame stamps come from outside (a camera, the bus): their difference is taken in floating
// point, where no stamp can overflow it.
double seconds_between(std::int64_t later_utime, std::int64_t earlier_utime) {
  return (static_cast<double>(later_utime) - static_cast<double>(earlier_utime)) * 1e-6;
}

}  // namespace

std::optional<std::string> check(const TrackerParams& p) {
  if (p.max_misses < 0) return "max_misses must not be negative";
  if (!(p.max_speed >= 0.0 && p.max_turn_rate >= 0.0)) return "max_speed and max_turn_rate must not be negative";
  if (!(p.gate_distance > 0.0 && p.gate_angle > 0.0)) return "gate_distance and gate_angle must be positive";
  if (!(p.position_gain > 0.0 && p.position_gain <= 1.0)) return "position_gain must be within (0, 1]";
  if (!(p.velocity_gain >= 0.0 && p.velocity_gain < 2.0)) return "velocity_gain must be within [0, 2)";
  if (!(p.quality_frames >= 1.0)) return "quality_frames must be at least 1";
  return std::nullopt;
}

CubeTracker::CubeTracker(const TrackerParams& params) : params_(params) {
  if (const auto problem = check(params)) throw UserError("cube tracker: " + *problem);
}

bool CubeTracker::accepts(const CubeTrack& predicted, const CubeObservation& seen,
                          double unseen_s) const {
  const double jump = (seen.pose.position - predicted.pose.position).norm();
  const double turn = std::abs(wrap_angle(seen.pose.theta - predicted.pose.theta));
  return jump <= params_.max_speed * unseen_s + params_.gate_distance &&
         turn <= params_.max_turn_rate * unseen_s + params_.gate_angle;
}

void CubeTracker::correct(CubeTrack& track, const CubeObservation& seen, double unseen_s) const {
  const Vec2 residual = seen.pose.position - track.pose.position;
  const double turn = wrap_angle(seen.pose.theta - track.pose.theta);
  track.pose.position += params_.position_gain * residual;
  track.pose.theta = wrap_angle(track.pose.theta + params_.position_gain * turn);
  if (unseen_s >= kMinVelocityDt) {  // the residual built up since the last detection
    track.velocity.linear += (params_.velocity_gain / unseen_s) * residual;
    track.velocity.angular += (params_.velocity_gain / unseen_s) * turn;
    const double speed = track.velocity.linear.norm();
    if (speed > params_.max_speed) track.velocity.linear *= params_.max_speed / speed;
    track.velocity.angular = std::clamp(track.velocity.angular, -params_.max_turn_rate, params_.max_turn_rate);
  }
}

TrackerUpdate CubeTracker::update(std::int64_t utime, const std::vector<CubeObservation>& observations) {
  // A clock that steps back (a video restarting) predicts nothing.
  const double dt = last_utime_ ? std::max(0.0, seconds_between(utime, *last_utime_)) : 0.0;
  last_utime_ = utime;
  std::map<int, const CubeObservation*> seen;
  for (const CubeObservation& o : observations) seen[o.cube] = &o;

  const double smoothing = 1.0 / params_.quality_frames;
  TrackerUpdate result;
  std::vector<CubeTrack> next;
  for (CubeTrack track : tracks_) {
    track.pose.position += track.velocity.linear * dt;
    track.pose.theta = wrap_angle(track.pose.theta + track.velocity.angular * dt);
    ++track.age;
    const auto it = seen.find(track.cube);
    bool hit = false;
    if (it != seen.end()) {
      const double unseen_s = std::max(0.0, seconds_between(utime, track.last_seen_utime));
      hit = accepts(track, *it->second, unseen_s);
      if (hit) {
        correct(track, *it->second, unseen_s);
        track.last_seen_utime = utime;
      } else {
        ++result.outliers;
      }
      seen.erase(it);
    }
    track.misses = hit ? 0 : track.misses + 1;
    track.quality += smoothing * ((hit ? 1.0 : 0.0) - track.quality);
    if (track.misses > params_.max_misses) {
      ++result.dropped;
      continue;
    }
    next.push_back(track);
  }
  for (const auto& [cube, o] : seen) {  // cubes without a track start one
    next.push_back({cube, o->type, o->pose, Twist2{}, 0, 0, smoothing, utime});
    ++result.started;
  }
  std::sort(next.begin(), next.end(), [](const CubeTrack& a, const CubeTrack& b) { return a.cube < b.cube; });
  tracks_ = std::move(next);
  return result;
}

}  // namespace mmc::vision
