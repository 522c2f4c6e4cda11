#pragma once
// Camera-to-table calibration: which table point each pixel sees.
//
// The core is a homography from (undistorted) image pixels to the reference plane, the plane the
// fixed reference tags lie in (the table top). It is fitted to the detected corners of four or
// more reference tags at known table positions; its reprojection error (pixels) says how well.
// Optionally a lens model (OpenCV camera matrix and distortion coefficients, from a checkerboard
// calibration) removes lens distortion first.
//
// Cube tags are not in the reference plane: they sit on the cube tops, a tag height h above it.
// A ray through a pixel meets the reference plane at p₀ and the tag plane at
// p = c + (p₀ − c)·(H − h)/H, where (c, H) is the camera centre (its foot point on the table and
// its height). The centre is either given or recovered from the homography and the camera
// matrix; without it only points in the reference plane can be located.

#include <array>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/geometry.hpp"
#include "vision/tag_detector.hpp"

namespace mmc::vision {

/// A tag lying flat on the table at a known pose.
struct ReferenceTag {
  int id = 0;
  Pose2 pose;         // centre; theta turns the tag's up away from north
  double size = 0.0;  // edge of the detection quad (AprilTag's "tag size"), m
};

/// Table positions of a reference tag's quad corners, in the detector's corner order
/// (the tag's bottom-left, bottom-right, top-right, top-left).
std::array<Vec2, 4> reference_corners(const ReferenceTag& tag);

/// A lens as OpenCV models it: pixel = K·distort(normalised point).
struct LensModel {
  Eigen::Matrix3d camera_matrix = Eigen::Matrix3d::Identity();
  std::vector<double> distortion;  // k1 k2 p1 p2 [k3 [k4 k5 k6]], empty for none
};

class TableCalibration {
 public:
  /// The identity without lens or camera centre (pixels read as table coordinates): a
  /// placeholder until a fitted calibration is assigned.
  TableCalibration() : TableCalibration(Eigen::Matrix3d::Identity(), std::nullopt, std::nullopt) {}
  TableCalibration(const Eigen::Matrix3d& image_to_table, std::optional<LensModel> lens,
                   std::optional<Eigen::Vector3d> camera_center);

  const Eigen::Matrix3d& image_to_table() const { return image_to_table_; }
  const std::optional<LensModel>& lens() const { return lens_; }
  /// The camera centre in table coordinates (m, z above the reference plane), when known.
  const std::optional<Eigen::Vector3d>& camera_center() const { return camera_center_; }

  /// Image pixels with the lens distortion removed (unchanged without a lens model).
  std::vector<Vec2> undistort(const std::vector<Vec2>& pixels) const;
  /// The (x, y) of the point at `height` above the reference plane that the undistorted pixel
  /// sees. A non-zero height needs the camera centre.
  Vec2 to_table(const Vec2& undistorted, double height) const;
  /// The image pixel (with lens distortion) where the point at (x, y, height) appears.
  Vec2 to_image(const Vec2& table, double height) const;

 private:
  Eigen::Matrix3d image_to_table_;
  Eigen::Matrix3d table_to_image_;
  std::optional<LensModel> lens_;
  std::optional<Eigen::Vector3d> camera_center_;
};

struct CalibrationFit {
  TableCalibration calibration;
  double rms_px = 0.0;  // reprojection error of the reference tag corners
  double max_px = 0.0;
  std::vector<int> used;     // reference tag ids found in the frame
  std::vector<int> missing;  // reference tag ids not found
};

/// Fits the calibration to the reference tags among `detections`. Without a given camera
/// centre it is recovered when a lens model is given. Throws mmc::UserError when fewer than four
/// reference tags are detected (naming the missing ones) or the layout cannot be right.
CalibrationFit fit_table_calibration(const std::vector<TagDetection>& detections,
                                     const std::vector<ReferenceTag>& references,
                                     const std::optional<LensModel>& lens,
                                     const std::optional<Eigen::Vector3d>& camera_center);

/// The camera centre of a pinhole camera with matrix K whose view of the table plane is the
/// homography `table_to_image`. Throws mmc::UserError when it comes out below the table.
Eigen::Vector3d camera_center_from_homography(const Eigen::Matrix3d& table_to_image,
                                              const Eigen::Matrix3d& camera_matrix);

}  // namespace mmc::vision
