#include "coil_driver/current_limits.hpp"

#include <algorithm>
#include <cmath>

namespace mmc::coil {
namespace {

struct ScaleBound {
  double scale = 1.0;
  SaturationBound bound = SaturationBound::kNone;
};

// The largest s in [0, 1] with |base_k + s·direction_k| ≤ limit_k, for a base inside the box.
ScaleBound box_scale(const CurrentLine& line, const Vec3& limit) {
  ScaleBound result;
  for (int k = 0; k < kChannels; ++k) {
    const double u = line.direction(k);
    const double a = line.base(k);
    double s = 1.0;
    if (u > 0.0) s = (limit(k) - a) / u;
    if (u < 0.0) s = (-limit(k) - a) / u;
    if (s < result.scale) result = {s, SaturationBound::kCurrent};
  }
  return result;
}

// The largest s in [0, 1] with Σ R_k (a_k + s u_k)² ≤ P for a base inside: the upper root of
// A s² + 2B s + C = 0, with C ≤ 0, in the form that does not cancel.
double power_scale(const CurrentLine& line, const Vec3& resistance, double max_power) {
  const Vec3& a = line.base;
  const Vec3& u = line.direction;
  const double A = (resistance.array() * u.array().square()).sum();
  if (!(A > 0.0)) return 1.0;
  const double B = (resistance.array() * a.array() * u.array()).sum();
  const double C = coil_power(a, resistance) - max_power;
  const double root_disc = std::sqrt(std::max(0.0, B * B - A * C));
  const double s = B > 0.0 ? -C / (B + root_disc) : (-B + root_disc) / A;
  return std::min(1.0, s);
}

// The largest point of a finite line whose base is inside the limits.
Saturation saturate_from_inside(const CurrentLine& line, const EndpointLimits& limits) {
  const Vec3 aim_current = limits.max_current * (1.0 - kLimitMargin);
  const double aim_power = limits.max_power * (1.0 - kLimitMargin);
  const ScaleBound box = box_scale(line, aim_current);
  // Within the box the numbers are bounded, so the power quadratic cannot overflow even when
  // the requested direction is enormous.
  const double box_s = std::max(0.0, box.scale);
  const CurrentLine boxed{line.base, box_s * line.direction};
  const double power_s = std::max(0.0, power_scale(boxed, limits.resistance, aim_power));
  Saturation result;
  result.scale = box_s * power_s;
  result.bound = power_s < 1.0 ? SaturationBound::kPower : box.bound;
  result.current = line.at(result.scale);
  if (!within_limits(result.current, limits)) {
    // Only reachable through rounding far beyond the margin; the base is inside by contract.
    result.scale = 0.0;
    result.current = line.base;
  }
  return result;
}

}  // namespace

double coil_power(const Vec3& current, const Vec3& resistance) {
  return resistance(0) * current(0) * current(0) + resistance(1) * current(1) * current(1) +
         resistance(2) * current(2) * current(2);
}

bool within_limits(const Vec3& current, const EndpointLimits& limits) {
  if (!current.allFinite()) return false;
  for (int k = 0; k < kChannels; ++k) {
    if (std::abs(current(k)) > limits.max_current(k)) return false;
  }
  return coil_power(current, limits.resistance) <= limits.max_power;
}

Saturation saturate(const CurrentLine& line, const EndpointLimits& limits) {
  if (!line.base.allFinite() || !line.direction.allFinite()) {
    Saturation none;
    none.current = Vec3::Zero();
    none.scale = 0.0;
    none.direction_kept = false;
    return none;
  }
  if (within_limits(line.base, limits)) return saturate_from_inside(line, limits);
  // Zero current is inside any limits: scale the requested end point toward it.
  Saturation fallback = saturate_from_inside({Vec3::Zero(), line.at(1.0)}, limits);
  fallback.direction_kept = false;
  return fallback;
}

Vec3 rate_limit(const Vec3& previous, const Vec3& target, const Vec3& max_rate, double dt) {
  if (!target.allFinite() || !(dt > 0.0)) return previous;
  const Vec3 delta = target - previous;
  double t = 1.0;
  for (int k = 0; k < kChannels; ++k) {
    const double step = max_rate(k) * dt * (1.0 - kLimitMargin);
    if (std::abs(delta(k)) > step) t = std::min(t, step / std::abs(delta(k)));
  }
  if (t >= 1.0) return target;
  return previous + t * delta;
}

}  // namespace mmc::coil
