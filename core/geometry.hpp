#pragma once
// Plane geometry of the workspace: vectors, SE(2) poses and angles.
//
// All quantities are SI (metres, radians). Angles are counter-clockwise, world frame x east,
// y north (docs/architecture.md, "Frames and conventions").

#include <numbers>

#include <Eigen/Core>

namespace mmc {

using Vec2 = Eigen::Vector2d;

inline constexpr double kPi = std::numbers::pi;

/// Degrees to radians, for values people write (the code works in radians).
constexpr double radians(double degrees) { return degrees * kPi / 180.0; }
/// Radians to degrees, for what people read.
constexpr double degrees(double radians) { return radians * 180.0 / kPi; }

/// Wraps an angle to (−π, π].
double wrap_angle(double angle);

/// The vector v turned counter-clockwise by `angle`.
Vec2 rotate(const Vec2& v, double angle);

/// The vector v turned a quarter turn counter-clockwise: (−v.y, v.x).
inline Vec2 perp(const Vec2& v) { return {-v.y(), v.x()}; }
/// The z component of a × b, with a and b in the plane: |a|·|b|·sin of the angle from a to b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Angle of v from the world +x axis, in (−π, π].
double heading_of(const Vec2& v);

/// A rigid pose in the plane: a frame at `position`, turned by `theta` from the world frame.
struct Pose2 {
  Vec2 position = Vec2::Zero();
  double theta = 0.0;

  /// A point given in this frame, expressed in the world frame.
  Vec2 to_world(const Vec2& local) const { return position + rotate(local, theta); }
  /// A world point expressed in this frame.
  Vec2 to_local(const Vec2& world) const { return rotate(world - position, -theta); }
  /// The pose `other` (given in this frame) expressed in the world frame.
  Pose2 compose(const Pose2& other) const {
    return {to_world(other.position), theta + other.theta};
  }
  Pose2 inverse() const { return {rotate(-position, -theta), -theta}; }

  bool operator==(const Pose2&) const = default;
};

/// Linear and angular velocity of a body in the world frame.
struct Twist2 {
  Vec2 linear = Vec2::Zero();
  double angular = 0.0;

  bool operator==(const Twist2&) const = default;
};

}  // namespace mmc
