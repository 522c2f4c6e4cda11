#include "sim/render/camera_model.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include <Eigen/Geometry>

namespace mmc::sim {

PinholeCamera::PinholeCamera(int width, int height, const CameraIntrinsics& intrinsics,
                             const Eigen::Matrix3d& rotation, const Eigen::Vector3d& center,
                             const LensDistortion& distortion)
    : width_(width),
      height_(height),
      intrinsics_(intrinsics),
      rotation_(rotation),
      center_(center),
      distortion_(distortion) {
  assert(width > 0 && height > 0 && intrinsics.fx > 0.0 && intrinsics.fy > 0.0);
}

PinholeCamera PinholeCamera::overhead(const OverheadCameraSpec& spec) {
  // Looking straight down: camera x is east, camera y (image down) is south, the optical axis
  // points into the table.
  Eigen::Matrix3d nadir;
  nadir << 1.0, 0.0, 0.0,  //
      0.0, -1.0, 0.0,      //
      0.0, 0.0, -1.0;
  const Eigen::Matrix3d rotation = Eigen::AngleAxisd(spec.yaw, Eigen::Vector3d::UnitZ()).matrix() *
                                   nadir *
                                   Eigen::AngleAxisd(spec.tilt, Eigen::Vector3d::UnitX()).matrix();
  const Eigen::Vector3d axis = rotation.col(2);
  const Eigen::Vector3d aim(spec.aim.x(), spec.aim.y(), 0.0);
  // Back off along the optical axis until the centre is height_m above the table.
  const Eigen::Vector3d center = aim - (spec.height_m / -axis.z()) * axis;
  const CameraIntrinsics k{spec.focal_px, spec.focal_px, 0.5 * (spec.width - 1),
                           0.5 * (spec.height - 1)};
  return PinholeCamera(spec.width, spec.height, k, rotation, center, spec.distortion);
}

Eigen::Matrix3d PinholeCamera::camera_matrix() const {
  Eigen::Matrix3d k;
  k << intrinsics_.fx, 0.0, intrinsics_.cx,  //
      0.0, intrinsics_.fy, intrinsics_.cy,   //
      0.0, 0.0, 1.0;
  return k;
}

bool PinholeCamera::distorts() const {
  return std::any_of(distortion_.begin(), distortion_.end(), [](double k) { return k != 0.0; });
}

Vec2 PinholeCamera::project(const Eigen::Vector3d& world) const {
  const Eigen::Vector3d c = rotation_.transpose() * (world - center_);
  assert(c.z() > 0.0);
  return distort({intrinsics_.fx * c.x() / c.z() + intrinsics_.cx,
                  intrinsics_.fy * c.y() / c.z() + intrinsics_.cy});
}

Vec2 PinholeCamera::distort(const Vec2& ideal) const {
  const auto [k1, k2, p1, p2, k3] = distortion_;
  const double x = (ideal.x() - intrinsics_.cx) / intrinsics_.fx;
  const double y = (ideal.y() - intrinsics_.cy) / intrinsics_.fy;
  const double r2 = x * x + y * y;
  const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const double xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
  const double yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
  return {intrinsics_.fx * xd + intrinsics_.cx, intrinsics_.fy * yd + intrinsics_.cy};
}

Vec2 PinholeCamera::undistort(const Vec2& distorted) const {
  // Fixed point of ideal = distorted − (distort(ideal) − ideal).
  Vec2 ideal = distorted;
  for (int i = 0; i < 20; ++i) ideal = distorted - (distort(ideal) - ideal);
  return ideal;
}

Eigen::Matrix3d PinholeCamera::plane_to_image(double z) const {
  // A plane point (x, y, z) in camera coordinates is x·Rᵀe₁ + y·Rᵀe₂ + Rᵀ(z·e₃ − C).
  Eigen::Matrix3d columns;
  columns.col(0) = rotation_.transpose().col(0);
  columns.col(1) = rotation_.transpose().col(1);
  columns.col(2) = rotation_.transpose() * (Eigen::Vector3d(0.0, 0.0, z) - center_);
  return camera_matrix() * columns;
}

}  // namespace mmc::sim
