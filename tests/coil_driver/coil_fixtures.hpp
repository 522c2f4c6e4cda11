#pragma once
// Shared test settings for the coil driver suite: a calibrated-looking (non-diagonal) model
// with an offset, and limits of a small lab coil system.

#include <cmath>

#include <Eigen/Geometry>

#include "coil_driver/coil_controller.hpp"
#include "coil_driver/field_model.hpp"

namespace mmc::coil::testing {

/// Near-Helmholtz gains (~0.9 mT/A) with a few percent cross-coupling and an earth-like offset.
inline FieldModel coupled_model() {
  Mat3 m;
  m << 9.0e-4, 2.0e-5, -1.5e-5,
       -1.0e-5, 8.8e-4, 2.5e-5,
       3.0e-5, -2.0e-5, 1.1e-3;
  return FieldModel(m, Vec3(1.0e-5, 2.0e-5, -4.5e-5));
}

/// An ideal diagonal model without offset, for tests whose numbers are worked by hand.
inline FieldModel diagonal_model(double gain = 1e-3) {
  return FieldModel(Mat3::Identity() * gain, Vec3::Zero());
}

inline ThermalParams cool_coil() { return ThermalParams{25.0, 600.0, 1.0, 60.0, 80.0}; }

inline ControllerSettings lab_settings() {
  ControllerSettings s;
  s.command.max_magnitude = 0.006;
  s.command.pivot_elevation = 0.3;
  s.limits.max_current = Vec3(5.0, 5.0, 4.0);
  s.limits.resistance = Vec3(1.5, 1.5, 1.2);
  s.limits.max_power = 60.0;
  s.max_rate = Vec3(400.0, 400.0, 300.0);
  s.thermal = {cool_coil(), cool_coil(), cool_coil()};
  s.watchdog_timeout = 0.5;
  s.max_step = 0.02;
  return s;
}

/// The angle between two vectors, radians (any magnitude: normalised first).
inline double angle_between(const Vec3& a, const Vec3& b) {
  const Vec3 u = a / a.stableNorm();
  const Vec3 v = b / b.stableNorm();
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

}  // namespace mmc::coil::testing
