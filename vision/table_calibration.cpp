#include "vision/table_calibration.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "core/error.hpp"

namespace mmc::vision {
namespace {

Vec2 apply_homography(const Eigen::Matrix3d& h, const Vec2& p) {
  const Eigen::Vector3d q = h * Eigen::Vector3d(p.x(), p.y(), 1.0);
  return {q.x() / q.z(), q.y() / q.z()};
}

cv::Mat to_cv(const Eigen::Matrix3d& m) {
  cv::Mat out;
  cv::eigen2cv(m, out);
  return out;
}

std::vector<cv::Point2d> to_cv(const std::vector<Vec2>& points) {
  std::vector<cv::Point2d> out;
  out.reserve(points.size());
  for (const Vec2& p : points) out.emplace_back(p.x(), p.y());
  return out;
}

std::string id_list(const std::vector<int>& ids) {
  std::string text;
  for (int id : ids) text += (text.empty() ? "" : ", ") + std::to_string(id);
  return text;
}

}  // namespace

std::array<Vec2, 4> reference_corners(const ReferenceTag& tag) {
  const double h = 0.5 * tag.size;
  return {tag.pose.to_world({-h, -h}), tag.pose.to_world({h, -h}), tag.pose.to_world({h, h}),
          tag.pose.to_world({-h, h})};
}

TableCalibration::TableCalibration(const Eigen::Matrix3d& image_to_table,
                                   std::optional<LensModel> lens,
                                   std::optional<Eigen::Vector3d> camera_center)
    : image_to_table_(image_to_table),
      table_to_image_(image_to_table.inverse()),
      lens_(std::move(lens)),
      camera_center_(std::move(camera_center)) {}

std::vector<Vec2> TableCalibration::undistort(const std::vector<Vec2>& pixels) const {
  if (!lens_ || lens_->distortion.empty() || pixels.empty()) return pixels;
  std::vector<cv::Point2d> out;
  const cv::Mat k = to_cv(lens_->camera_matrix);
  cv::undistortPoints(to_cv(pixels), out, k, lens_->distortion, cv::noArray(), k);
  std::vector<Vec2> undistorted;
  undistorted.reserve(out.size());
  for (const cv::Point2d& p : out) undistorted.emplace_back(p.x, p.y);
  return undistorted;
}

Vec2 TableCalibration::to_table(const Vec2& undistorted, double height) const {
  const Vec2 on_reference = apply_homography(image_to_table_, undistorted);
  if (height == 0.0) return on_reference;
  assert(camera_center_ && camera_center_->z() > height);
  const Vec2 foot = camera_center_->head<2>();
  return foot + (on_reference - foot) * ((camera_center_->z() - height) / camera_center_->z());
}

Vec2 TableCalibration::to_image(const Vec2& table, double height) const {
  Vec2 on_reference = table;
  if (height != 0.0) {
    assert(camera_center_ && camera_center_->z() > height);
    const Vec2 foot = camera_center_->head<2>();
    on_reference = foot + (table - foot) * (camera_center_->z() / (camera_center_->z() - height));
  }
  const Vec2 pixel = apply_homography(table_to_image_, on_reference);
  if (!lens_ || lens_->distortion.empty()) return pixel;
  const Eigen::Vector3d ray = lens_->camera_matrix.inverse() * Eigen::Vector3d(pixel.x(), pixel.y(), 1.0);
  std::vector<cv::Point2d> distorted;
  cv::projectPoints(std::vector<cv::Point3d>{{ray.x() / ray.z(), ray.y() / ray.z(), 1.0}},
                    cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), to_cv(lens_->camera_matrix),
                    lens_->distortion, distorted);
  return {distorted[0].x, distorted[0].y};
}

Eigen::Vector3d camera_center_from_homography(const Eigen::Matrix3d& table_to_image,
                                              const Eigen::Matrix3d& camera_matrix) {
  // K⁻¹·H = λ·[r1 r2 t] for the table-to-camera rotation R and translation t.
  const Eigen::Matrix3d m = camera_matrix.inverse() * table_to_image;
  double scale = 2.0 / (m.col(0).norm() + m.col(1).norm());
  if (m(2, 2) * scale < 0.0) scale = -scale;  // the table lies in front of the camera
  Eigen::Matrix3d r;
  r.col(0) = scale * m.col(0);
  r.col(1) = scale * m.col(1);
  r.col(2) = r.col(0).cross(r.col(1));
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d rotation = svd.matrixU() * svd.matrixV().transpose();  // nearest rotation
  const Eigen::Vector3d t = scale * m.col(2);
  const Eigen::Vector3d center = -rotation.transpose() * t;
  if (!(center.z() > 0.0)) {
    throw UserError("camera calibration: the reference tags put the camera below the table "
                    "(is the reference layout mirrored, or the camera matrix wrong?)");
  }
  return center;
}

CalibrationFit fit_table_calibration(const std::vector<TagDetection>& detections,
                                     const std::vector<ReferenceTag>& references,
                                     const std::optional<LensModel>& lens,
                                     const std::optional<Eigen::Vector3d>& camera_center) {
  std::vector<Vec2> pixels;
  std::vector<Vec2> table;
  std::vector<int> used;
  std::vector<int> missing;
  for (const ReferenceTag& ref : references) {
    const TagDetection* best = nullptr;
    for (const TagDetection& d : detections) {
      if (d.id == ref.id && (best == nullptr || d.decision_margin > best->decision_margin)) best = &d;
    }
    if (best == nullptr) {
      missing.push_back(ref.id);
      continue;
    }
    used.push_back(ref.id);
    const std::array<Vec2, 4> corners = reference_corners(ref);
    for (std::size_t k = 0; k < 4; ++k) {
      pixels.push_back(best->corners[k]);
      table.push_back(corners[k]);
    }
  }
  if (used.size() < 4) {
    throw UserError("camera calibration: " + std::to_string(used.size()) +
                    " reference tags found in the frame, at least 4 are needed (missing: " +
                    id_list(missing) + ")");
  }
  const TableCalibration no_center(Eigen::Matrix3d::Identity(), lens, std::nullopt);
  const std::vector<Vec2> undistorted = no_center.undistort(pixels);
  // Fit table → image, so the least-squares error is measured in pixels, where the noise is.
  const cv::Mat h = cv::findHomography(to_cv(table), to_cv(undistorted), 0);
  if (h.empty()) throw UserError("camera calibration: the reference tag corners admit no homography");
  Eigen::Matrix3d table_to_image;
  cv::cv2eigen(h, table_to_image);

  double sum_sq = 0.0;
  double max_px = 0.0;
  for (std::size_t k = 0; k < table.size(); ++k) {
    const double e = (apply_homography(table_to_image, table[k]) - undistorted[k]).norm();
    sum_sq += e * e;
    max_px = std::max(max_px, e);
  }
  std::optional<Eigen::Vector3d> center = camera_center;
  if (!center && lens) center = camera_center_from_homography(table_to_image, lens->camera_matrix);
  return {TableCalibration(table_to_image.inverse(), lens, center),
          std::sqrt(sum_sq / static_cast<double>(table.size())), max_px, used, missing};
}

}  // namespace mmc::vision
