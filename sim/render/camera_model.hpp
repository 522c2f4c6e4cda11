#pragma once
// An ideal pinhole camera above the table, for synthetic overhead camera frames.
//
// World frame as in docs/architecture.md, "Frames and conventions" (x east, y north, origin at the lower-left inner corner of
// the walls) with z up out of the table, in metres. The camera frame is OpenCV's: x to the right
// of the image, y down, z along the optical axis. Pixel coordinates are OpenCV's too: the centre
// of the top-left pixel is (0, 0), so pixel (u, v) covers [u − ½, u + ½] × [v − ½, v + ½].
//
// The lens may distort as OpenCV models it (radial k1 k2 k3, tangential p1 p2): a point at
// normalised image coordinates (x, y) appears at (x, y)·(1 + k1·r² + k2·r⁴ + k3·r⁶) plus the
// tangential terms, r² = x² + y², before the camera matrix turns it into pixels.

#include <array>

#include <Eigen/Core>

#include "core/geometry.hpp"

namespace mmc::sim {

/// Focal lengths and principal point in pixels (OpenCV's camera matrix K).
struct CameraIntrinsics {
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
};

/// OpenCV's order: k1, k2, p1, p2, k3. All zero for an ideal lens.
using LensDistortion = std::array<double, 5>;

/// How an overhead camera is mounted. With tilt and yaw zero it looks straight down, image up
/// is world north and image right is world east.
struct OverheadCameraSpec {
  int width = 1280;   // pixels
  int height = 1024;
  double focal_px = 4800.0;  // focal length in pixels (square pixels, principal point centred)
  double height_m = 0.3;     // height of the camera centre above the table
  Vec2 aim = Vec2::Zero();   // table point the optical axis passes through, m
  /// Rotation about the image x axis, rad: positive turns the view toward north, so the camera
  /// sits south of the aim point and sees the cubes' south faces.
  double tilt = 0.0;
  /// Rotation about the vertical, rad: positive turns the camera counter-clockwise seen from
  /// above, so the scene turns clockwise in the image.
  double yaw = 0.0;
  LensDistortion distortion{};
};

class PinholeCamera {
 public:
  /// `rotation` turns camera-frame vectors into world-frame vectors; `center` is the camera
  /// centre in the world.
  PinholeCamera(int width, int height, const CameraIntrinsics& intrinsics,
                const Eigen::Matrix3d& rotation, const Eigen::Vector3d& center,
                const LensDistortion& distortion = {});
  static PinholeCamera overhead(const OverheadCameraSpec& spec);

  int width() const { return width_; }
  int height() const { return height_; }
  const CameraIntrinsics& intrinsics() const { return intrinsics_; }
  /// K as a matrix, as OpenCV's calibration functions take it.
  Eigen::Matrix3d camera_matrix() const;
  const Eigen::Vector3d& center() const { return center_; }
  const Eigen::Matrix3d& rotation() const { return rotation_; }
  const LensDistortion& distortion() const { return distortion_; }
  bool distorts() const;

  /// The pixel a world point appears at, lens distortion included; the point must be in front
  /// of the camera.
  Vec2 project(const Eigen::Vector3d& world) const;
  /// The homography from the horizontal plane at height z to ideal (undistorted) pixels:
  /// (x, y, 1) ↦ (u, v, 1) up to scale.
  Eigen::Matrix3d plane_to_image(double z) const;
  /// Where the lens moves an ideal pixel to.
  Vec2 distort(const Vec2& ideal) const;
  /// The ideal pixel that the lens moves to `distorted` (the inverse of distort, by fixed-point
  /// iteration, accurate to far below a pixel for the distortion of real lenses).
  Vec2 undistort(const Vec2& distorted) const;

 private:
  int width_;
  int height_;
  CameraIntrinsics intrinsics_;
  Eigen::Matrix3d rotation_;  // camera to world
  Eigen::Vector3d center_;
  LensDistortion distortion_;
};

}  // namespace mmc::sim
