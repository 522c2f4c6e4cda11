#include "core/geometry.hpp"

#include <cmath>

namespace mmc {

double wrap_angle(double angle) {
  double wrapped = std::remainder(angle, 2.0 * kPi);  // in [−π, π]
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

Vec2 rotate(const Vec2& v, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

double heading_of(const Vec2& v) { return std::atan2(v.y(), v.x()); }

}  // namespace mmc
