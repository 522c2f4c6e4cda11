#pragma once
// AprilTag 3 detection on grey images, behind an RAII wrapper with every detector parameter
// that matters exposed.
//
// Pixel coordinates are OpenCV's: the centre of the top-left pixel is (0, 0). (AprilTag puts
// that centre at (0.5, 0.5); the wrapper shifts its results.) The caller's image is never
// modified: the detector works on its own copy.

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/geometry.hpp"
#include "vision/tag_family.hpp"

namespace mmc::vision {

struct DetectorParams {
  std::string family = "tag36h11";
  /// Quads are searched on an image decimated by this factor (decoding is always done at full
  /// resolution): 2 is about four times faster than 1 and loses little on tags above ~20 px.
  double decimation = 2.0;
  /// Gaussian blur σ (pixels) of the image quads are searched in; negative sharpens.
  double blur_sigma = 0.0;
  int threads = 1;
  /// Snap quad edges to strong gradients of the full-resolution image (matters with decimation).
  bool refine_edges = true;
  /// Sharpening of the sampled bits before decoding.
  double sharpening = 0.25;
  /// Smallest local grey-level contrast (max − min around a pixel) thresholded at all; flatter
  /// regions are left out of the quad search. AprilTag's own default, 5, suits dim scenes, but
  /// on a sensor with noise σ ≈ 3 it turns the flat table into thousands of spurious segments
  /// and costs ten times the time; printed tags keep a contrast above 100 even where the light
  /// falls off by 30 %.
  int min_white_black_diff = 40;
  /// Bit errors corrected when decoding (0..2); anything above 0 accepts false positives on
  /// noisy frames, so 0 is the default.
  int max_hamming = 0;
};

/// What is wrong with `params`, if anything.
std::optional<std::string> check(const DetectorParams& params);

/// The smallest side, in pixels of the image quads are searched in (the image over
/// `decimation`), of an image the detector takes. A tag spans 8 cells inside its white border
/// and the quad search needs about 2 px a cell, so a smaller image cannot show a tag it would
/// find; and AprilTag 3.3 reads outside its buffers when that image is 2 px or less a side (a
/// 1x1 frame crashed `mmc calibrate-camera`).
inline constexpr int kMinQuadImageSide = 16;

/// The smallest width and height (px) of an image the detector takes with `params`:
/// kMinQuadImageSide times the decimation, rounded up.
int min_image_side(const DetectorParams& params);

struct TagDetection {
  int id = 0;
  int hamming = 0;               // bits corrected
  double decision_margin = 0.0;  // mean distance of the data bits from their threshold
  Vec2 center = Vec2::Zero();    // pixels: the projection of the tag's centre
  /// The detection quad's corners in AprilTag's order: the tag's bottom-left, bottom-right,
  /// top-right, top-left (counter-clockwise as seen on the image).
  std::array<Vec2, 4> corners{};
};

class TagDetector {
 public:
  /// Throws mmc::UserError for invalid parameters or an unknown family.
  explicit TagDetector(const DetectorParams& params);

  /// Tags in `image` (CV_8UC1 grey or CV_8UC3 BGR), sorted by id and then position. Throws
  /// mmc::UserError for another image type or an image smaller than min_image_side(params()).
  std::vector<TagDetection> detect(const cv::Mat& image);

  const DetectorParams& params() const { return params_; }
  const TagFamily& family() const { return family_; }

 private:
  using Destroy = void (*)(apriltag_detector_t*);
  DetectorParams params_;
  TagFamily family_;  // declared before the detector, which refers to it
  std::unique_ptr<apriltag_detector_t, Destroy> detector_;
  cv::Mat grey_;  // the copy handed to the C API
};

}  // namespace mmc::vision
