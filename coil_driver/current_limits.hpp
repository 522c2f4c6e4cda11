#pragma once
// Current limits: per-channel current, total power and per-channel rate of change.
//
// Both endpoint limits (|I_k| ≤ I_max,k and Σ R_k·I_k² ≤ P_max) bound a convex set of current
// vectors. A request outside it is not clipped channel by channel — that would turn the field
// — but walked back along a straight line of currents (CurrentLine) to the last point inside,
// so the field keeps its direction and only its magnitude shrinks. The rate limit moves from
// the previous output toward the target along the straight line between them, all channels
// slowed by one common factor; between two points of the convex set the whole ramp stays in
// it, and a ramp between two currents of one field direction keeps that direction.
//
// Every bound is aimed at with a relative margin (kLimitMargin) so that rounding can never
// land a result outside the true limit.

#include "coil_driver/channels.hpp"

namespace mmc::coil {

inline constexpr double kLimitMargin = 1e-9;

/// The endpoint limits: what any output current vector must satisfy.
struct EndpointLimits {
  Vec3 max_current = Vec3::Zero();  // A, per channel, > 0
  Vec3 resistance = Vec3::Zero();   // Ω, per channel, > 0 (for the power)
  double max_power = 0.0;           // W, > 0
};

/// Σ R_k·I_k², watts.
double coil_power(const Vec3& current, const Vec3& resistance);

/// True when `current` is finite and satisfies both endpoint limits.
bool within_limits(const Vec3& current, const EndpointLimits& limits);

/// Currents along a straight line, I(s) = base + s·direction.
struct CurrentLine {
  Vec3 base = Vec3::Zero();
  Vec3 direction = Vec3::Zero();
  Vec3 at(double s) const { return base + s * direction; }
};

enum class SaturationBound { kNone, kCurrent, kPower };

struct Saturation {
  Vec3 current = Vec3::Zero();
  double scale = 1.0;  // the s of the result; 1 when the whole request fits
  SaturationBound bound = SaturationBound::kNone;  // the limit that stopped it
  /// False when the line's base itself broke the limits (limits derated below what cancelling
  /// the offset needs): then the result is the request's end point scaled toward zero current,
  /// inside the limits but not on the line.
  bool direction_kept = true;
  bool saturated() const { return scale < 1.0 || !direction_kept; }
};

/// The point of `line` with the largest s in [0, 1] inside `limits`. A non-finite line gives
/// zero current. The result always satisfies within_limits(result.current, limits).
Saturation saturate(const CurrentLine& line, const EndpointLimits& limits);

/// One step from `previous` toward `target` lasting `dt` seconds: along the straight line
/// between them, no channel changing by more than max_rate_k·dt. A non-finite target, or a
/// non-positive dt, leaves `previous` unchanged.
Vec3 rate_limit(const Vec3& previous, const Vec3& target, const Vec3& max_rate, double dt);

}  // namespace mmc::coil
