#include "sim/render/camera_frame.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <Eigen/LU>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "sim/render/tag_render.hpp"

namespace mmc::sim {
namespace {

Vec2 apply_homography(const Eigen::Matrix3d& h, double u, double v) {
  const Eigen::Vector3d q = h * Eigen::Vector3d(u, v, 1.0);
  return {q.x() / q.z(), q.y() / q.z()};
}

// The pixels covering `points` (with a one-pixel margin for anti-aliasing), inside the image.
cv::Rect pixel_box(const std::vector<Vec2>& points, int width, int height) {
  double u0 = points[0].x(), u1 = u0, v0 = points[0].y(), v1 = v0;
  for (const Vec2& p : points) {
    u0 = std::min(u0, p.x());
    u1 = std::max(u1, p.x());
    v0 = std::min(v0, p.y());
    v1 = std::max(v1, p.y());
  }
  const int left = std::max(0, static_cast<int>(std::floor(u0)) - 1);
  const int top = std::max(0, static_cast<int>(std::floor(v0)) - 1);
  const int right = std::min(width - 1, static_cast<int>(std::ceil(u1)) + 1);
  const int bottom = std::min(height - 1, static_cast<int>(std::ceil(v1)) + 1);
  if (right < left || bottom < top) return {};
  return {left, top, right - left + 1, bottom - top + 1};
}

// Sets each pixel of `box` to the mean over n × n samples of `shade(u, v)`: a grey level where
// the surface covers the sample, nothing where it does not (the pixel's value shows through).
template <class Shade>
void paint(cv::Mat& image, const cv::Rect& box, int n, const Shade& shade) {
  const double step = 1.0 / n;
  const double samples = static_cast<double>(n * n);
  for (int v = box.y; v < box.y + box.height; ++v) {
    float* row = image.ptr<float>(v);
    for (int u = box.x; u < box.x + box.width; ++u) {
      double sum = 0.0;
      int covered = 0;
      for (int j = 0; j < n; ++j) {
        const double sv = v - 0.5 + (j + 0.5) * step;
        for (int i = 0; i < n; ++i) {
          if (const std::optional<double> grey = shade(u - 0.5 + (i + 0.5) * step, sv)) {
            sum += *grey;
            ++covered;
          }
        }
      }
      if (covered > 0) row[u] = static_cast<float>((sum + (samples - covered) * row[u]) / samples);
    }
  }
}

// A square lying in the horizontal plane at height z, centred at `pose` with half edge `half`:
// its local coordinates (s, t) run over [−1, 1]², s toward its east edge, t toward its north.
struct FlatSquare {
  Eigen::Matrix3d image_to_local;
  cv::Rect box;
};

FlatSquare flat_square(const PinholeCamera& camera, double z, const Pose2& pose, double half) {
  const double c = std::cos(pose.theta) * half;
  const double s = std::sin(pose.theta) * half;
  Eigen::Matrix3d local_to_plane;
  local_to_plane << c, -s, pose.position.x(),  //
      s, c, pose.position.y(),                 //
      0.0, 0.0, 1.0;
  const Eigen::Matrix3d local_to_image = camera.plane_to_image(z) * local_to_plane;
  std::vector<Vec2> corners;
  for (const Vec2& corner : {Vec2(-1, -1), Vec2(1, -1), Vec2(1, 1), Vec2(-1, 1)}) {
    corners.push_back(apply_homography(local_to_image, corner.x(), corner.y()));
  }
  return {local_to_image.inverse(), pixel_box(corners, camera.width(), camera.height())};
}

// Grey level of a printed tag at (s, t) ∈ [−1, 1]² of its full printed square.
double tag_grey(const TagPattern& tag, double s, double t, const SceneShades& shades) {
  const int w = tag.width();
  const int column = std::clamp(static_cast<int>(std::floor((s + 1.0) * 0.5 * w)), 0, w - 1);
  const int row = std::clamp(static_cast<int>(std::floor((1.0 - t) * 0.5 * w)), 0, w - 1);
  return tag.is_white(column, row) ? shades.white : shades.black;
}

void paint_table(cv::Mat& image, const Configuration& config, const PinholeCamera& camera,
                 const SceneShades& shades) {
  const Eigen::Matrix3d image_to_table = camera.plane_to_image(0.0).inverse();
  for (int v = 0; v < image.rows; ++v) {
    float* row = image.ptr<float>(v);
    for (int u = 0; u < image.cols; ++u) {
      const Vec2 p = apply_homography(image_to_table, u, v);
      const bool inside = p.x() >= 0.0 && p.y() >= 0.0 && p.x() <= config.workspace.width &&
                          p.y() <= config.workspace.height;
      row[u] = static_cast<float>(inside ? shades.table : shades.outside);
    }
  }
}

bool inside_convex(const std::vector<cv::Point2f>& hull, double u, double v) {
  int sign = 0;
  for (std::size_t k = 0; k < hull.size(); ++k) {
    const cv::Point2f& a = hull[k];
    const cv::Point2f& b = hull[(k + 1) % hull.size()];
    const double cross = (b.x - a.x) * (v - a.y) - (b.y - a.y) * (u - a.x);
    const int s = cross > 0.0 ? 1 : (cross < 0.0 ? -1 : 0);
    if (s == 0) continue;
    if (sign != 0 && s != sign) return false;
    sign = s;
  }
  return true;
}

// The cube's silhouette (its visible sides; the top is painted over it afterwards).
void paint_cube_sides(cv::Mat& image, const CubeState& cube, double r, const PinholeCamera& camera,
                      int n, double grey) {
  std::vector<cv::Point2f> projected;
  std::vector<Vec2> points;
  for (double z : {0.0, 2.0 * r}) {
    for (const Vec2& corner : {Vec2(-r, -r), Vec2(r, -r), Vec2(r, r), Vec2(-r, r)}) {
      const Vec2 p = cube.pose.to_world(corner);
      const Vec2 q = camera.project({p.x(), p.y(), z});
      points.push_back(q);
      projected.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()));
    }
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(projected, hull);
  paint(image, pixel_box(points, camera.width(), camera.height()), n,
        [&](double u, double v) -> std::optional<double> {
          if (!inside_convex(hull, u, v)) return std::nullopt;
          return grey;
        });
}

void paint_cube_top(cv::Mat& image, const CubeState& cube, double r, const PinholeCamera& camera,
                    const std::optional<TagPattern>& tag, double tag_fraction,
                    double occluded_fraction, int n, const SceneShades& shades) {
  const FlatSquare top = flat_square(camera, 2.0 * r, cube.pose, r);
  paint(image, top.box, n, [&](double u, double v) -> std::optional<double> {
    const Vec2 p = apply_homography(top.image_to_local, u, v);
    if (std::abs(p.x()) > 1.0 || std::abs(p.y()) > 1.0) return std::nullopt;
    if (p.x() < -1.0 + 2.0 * occluded_fraction) return shades.occluder;
    if (!tag || std::abs(p.x()) >= tag_fraction || std::abs(p.y()) >= tag_fraction) {
      return shades.white;
    }
    return tag_grey(*tag, p.x() / tag_fraction, p.y() / tag_fraction, shades);
  });
}

void paint_table_tag(cv::Mat& image, const TableTag& table_tag, const apriltag_family_t& family,
                     const PinholeCamera& camera, int n, const SceneShades& shades) {
  const TagPattern tag(family, table_tag.id);
  const double half = 0.5 * table_tag.size * tag.width() / tag.border_width();
  const FlatSquare square = flat_square(camera, 0.0, table_tag.pose, half);
  paint(image, square.box, n, [&](double u, double v) -> std::optional<double> {
    const Vec2 p = apply_homography(square.image_to_local, u, v);
    if (std::abs(p.x()) > 1.0 || std::abs(p.y()) > 1.0) return std::nullopt;
    return tag_grey(tag, p.x(), p.y(), shades);
  });
}

void apply_illumination(cv::Mat& image, const ImagingEffects& effects) {
  const double cu = std::cos(effects.illumination_direction);
  const double cv = std::sin(effects.illumination_direction);
  // Extent of the image along the direction, so the drop spans it exactly.
  const double extent = std::abs(cu) * (image.cols - 1) + std::abs(cv) * (image.rows - 1);
  const double u_mid = 0.5 * (image.cols - 1);
  const double v_mid = 0.5 * (image.rows - 1);
  for (int v = 0; v < image.rows; ++v) {
    float* row = image.ptr<float>(v);
    for (int u = 0; u < image.cols; ++u) {
      const double along = ((u - u_mid) * cu + (v - v_mid) * cv) / extent + 0.5;  // 0..1
      row[u] = static_cast<float>(row[u] * (1.0 - effects.illumination_drop * along));
    }
  }
}

void check_cube_index(int cube, const Configuration& config, const char* what) {
  if (cube < 0 || static_cast<std::size_t>(cube) >= config.cubes.size()) {
    throw UserError(std::string("camera scene: ") + what + " names cube " + std::to_string(cube) +
                    ", but the configuration has " + std::to_string(config.cubes.size()) +
                    " cubes");
  }
}

// The scene's grey levels as an ideal (distortion-free) camera sees it.
cv::Mat render_ideal(const Configuration& config, const PinholeCamera& camera,
                     const apriltag_family_t& family, const CameraScene& scene,
                     const std::vector<double>& occluded, const std::vector<std::uint64_t>& flipped,
                     int n, const SceneShades& shades) {
  const double r = config.cube_radius;
  cv::Mat image(camera.height(), camera.width(), CV_32FC1);
  paint_table(image, config, camera, shades);
  for (const TableTag& t : scene.table_tags) paint_table_tag(image, t, family, camera, n, shades);
  // All sides first: a top face is never hidden by another cube (every point between the camera
  // and a top face is higher than any cube), but a neighbour's side may project over it.
  for (const CubeState& cube : config.cubes) paint_cube_sides(image, cube, r, camera, n, shades.cube_side);
  for (std::size_t i = 0; i < config.cubes.size(); ++i) {
    std::optional<TagPattern> tag;
    if (scene.cube_tags[i] >= 0) tag.emplace(family, scene.cube_tags[i], flipped[i]);
    paint_cube_top(image, config.cubes[i], r, camera, tag, scene.tag_fraction, occluded[i], n, shades);
  }
  return image;
}

// For every output pixel, the ideal pixel its light comes from. The lens's displacement field is
// smooth, so it is solved exactly on a coarse grid and interpolated bilinearly in between
// (errors far below 0.01 px for real lenses).
struct SourceMap {
  cv::Mat u;  // CV_32FC1
  cv::Mat v;
  double reach = 0.0;  // how far outside the image the sources go, pixels
};

SourceMap lens_source_map(const PinholeCamera& camera) {
  constexpr int kStep = 8;
  const int w = camera.width();
  const int h = camera.height();
  const auto nodes = [](int size) {
    std::vector<int> at;
    for (int k = 0; k < size - 1; k += kStep) at.push_back(k);
    at.push_back(size - 1);
    return at;
  };
  const std::vector<int> us = nodes(w);
  const std::vector<int> vs = nodes(h);
  std::vector<Vec2> grid(us.size() * vs.size());
  SourceMap map{cv::Mat(h, w, CV_32FC1), cv::Mat(h, w, CV_32FC1)};
  for (std::size_t j = 0; j < vs.size(); ++j) {
    for (std::size_t i = 0; i < us.size(); ++i) {
      const Vec2 ideal = camera.undistort({static_cast<double>(us[i]), static_cast<double>(vs[j])});
      grid[j * us.size() + i] = ideal;
      map.reach = std::max({map.reach, -ideal.x(), -ideal.y(), ideal.x() - (w - 1), ideal.y() - (h - 1)});
    }
  }
  for (int v = 0; v < h; ++v) {
    const std::size_t j = std::min(static_cast<std::size_t>(v / kStep), vs.size() - 2);
    const double b = static_cast<double>(v - vs[j]) / (vs[j + 1] - vs[j]);
    float* row_u = map.u.ptr<float>(v);
    float* row_v = map.v.ptr<float>(v);
    for (int u = 0; u < w; ++u) {
      const std::size_t i = std::min(static_cast<std::size_t>(u / kStep), us.size() - 2);
      const double a = static_cast<double>(u - us[i]) / (us[i + 1] - us[i]);
      const Vec2 p = (1 - b) * ((1 - a) * grid[j * us.size() + i] + a * grid[j * us.size() + i + 1]) +
                     b * ((1 - a) * grid[(j + 1) * us.size() + i] + a * grid[(j + 1) * us.size() + i + 1]);
      row_u[u] = static_cast<float>(p.x());
      row_v[u] = static_cast<float>(p.y());
    }
  }
  return map;
}

// Renders on an ideal canvas wide enough for every pixel the lens pulls in, then resamples
// each output pixel from where its light comes from.
cv::Mat render_distorted(const Configuration& config, const PinholeCamera& camera,
                         const apriltag_family_t& family, const CameraScene& scene,
                         const std::vector<double>& occluded, const std::vector<std::uint64_t>& flipped,
                         int n, const SceneShades& shades) {
  const int w = camera.width();
  const int h = camera.height();
  SourceMap map = lens_source_map(camera);
  const double reach = map.reach;
  const int margin = static_cast<int>(std::ceil(reach)) + 2;
  CameraIntrinsics k = camera.intrinsics();
  k.cx += margin;
  k.cy += margin;
  const PinholeCamera canvas(w + 2 * margin, h + 2 * margin, k, camera.rotation(), camera.center());
  const cv::Mat ideal = render_ideal(config, canvas, family, scene, occluded, flipped, n, shades);
  map.u += margin;
  map.v += margin;
  cv::Mat image;
  cv::remap(ideal, image, map.u, map.v, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  return image;
}

}  // namespace

cv::Mat render_camera_frame(const Configuration& config, const PinholeCamera& camera,
                            const apriltag_family_t& family, const CameraScene& scene,
                            const ImagingEffects& effects, const SceneShades& shades) {
  if (scene.cube_tags.size() != config.cubes.size()) {
    throw UserError("camera scene: " + std::to_string(scene.cube_tags.size()) + " tag ids for " +
                    std::to_string(config.cubes.size()) + " cubes");
  }
  const std::size_t n_cubes = config.cubes.size();
  std::vector<double> occluded(n_cubes, 0.0);
  for (const TagOcclusion& o : scene.occlusions) {
    check_cube_index(o.cube, config, "an occlusion");
    occluded[static_cast<std::size_t>(o.cube)] = std::clamp(o.fraction, 0.0, 1.0);
  }
  std::vector<std::uint64_t> flipped(n_cubes, 0);
  for (const TagCorruption& c : scene.corruptions) {
    check_cube_index(c.cube, config, "a corruption");
    flipped[static_cast<std::size_t>(c.cube)] = c.flipped_bits;
  }
  const int n = std::max(1, effects.supersampling);
  cv::Mat image = camera.distorts()
                      ? render_distorted(config, camera, family, scene, occluded, flipped, n, shades)
                      : render_ideal(config, camera, family, scene, occluded, flipped, n, shades);

  if (effects.illumination_drop != 0.0) apply_illumination(image, effects);
  if (effects.blur_sigma_px > 0.0) {
    cv::GaussianBlur(image, image, cv::Size(0, 0), effects.blur_sigma_px, effects.blur_sigma_px,
                     cv::BORDER_REPLICATE);
  }
  if (effects.noise_sigma > 0.0) {
    cv::Mat noise(image.size(), CV_32FC1);
    cv::RNG rng(effects.noise_seed);
    rng.fill(noise, cv::RNG::NORMAL, 0.0, effects.noise_sigma);
    image += noise;
  }
  cv::Mat grey;
  image.convertTo(grey, CV_8UC1);  // rounds and saturates
  return grey;
}

Vec2 cube_top_center_in_image(const Configuration& config, const PinholeCamera& camera, int cube) {
  const Vec2& p = config.cubes.at(static_cast<std::size_t>(cube)).pose.position;
  return camera.project({p.x(), p.y(), 2.0 * config.cube_radius});
}

}  // namespace mmc::sim
