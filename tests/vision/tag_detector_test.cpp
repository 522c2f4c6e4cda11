// The AprilTag wrapper: OpenCV's pixel convention, an untouched input image, its parameters in
// effect, and results independent of the thread count.

#include "vision/tag_detector.hpp"

#include <algorithm>
#include <memory>

#include <apriltag/apriltag.h>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "core/error.hpp"
#include "sim/render/camera_frame.hpp"
#include "tests/support/synthetic_lab.hpp"
#include "tests/support/user_error.hpp"

namespace mmc::vision {
namespace {

using testing::LabOptions;
using testing::SyntheticLab;

// Mean offset of detected tag centres from where the camera projects the cube tops.
Vec2 mean_centre_offset(const std::vector<Vec2>& centres, const std::vector<int>& ids, const SyntheticLab& lab) {
  Vec2 sum = Vec2::Zero();
  int n = 0;
  for (std::size_t k = 0; k < centres.size(); ++k) {
    if (ids[k] >= static_cast<int>(lab.truth().cubes.size())) continue;  // a reference tag
    sum += centres[k] - sim::cube_top_center_in_image(lab.truth(), lab.camera(), ids[k]);
    ++n;
  }
  EXPECT_GT(n, 0);
  return sum / n;
}

TEST(TagDetector, CentresUseOpenCvsPixelConventionWhereAprilTagIsHalfAPixelOff) {
  const SyntheticLab lab(LabOptions{.cubes = 16, .seed = 4});
  const cv::Mat frame = lab.render();
  // AprilTag's C API directly: its pixel (0, 0) covers [0, 1]², so centres come out +½.
  TagFamily raw_family("tag36h11");
  std::unique_ptr<apriltag_detector_t, void (*)(apriltag_detector_t*)> raw(apriltag_detector_create(),
                                                                           apriltag_detector_destroy);
  raw->nthreads = 1;
  raw->quad_decimate = 1.0f;
  apriltag_detector_add_family_bits(raw.get(), raw_family.get(), 0);
  cv::Mat copy = frame.clone();
  image_u8_t view{copy.cols, copy.rows, static_cast<int32_t>(copy.step[0]), copy.data};
  std::unique_ptr<zarray_t, void (*)(zarray_t*)> found(apriltag_detector_detect(raw.get(), &view),
                                                       apriltag_detections_destroy);
  std::vector<Vec2> raw_centres;
  std::vector<int> raw_ids;
  for (int i = 0; i < zarray_size(found.get()); ++i) {
    apriltag_detection_t* d = nullptr;
    zarray_get(found.get(), i, &d);
    raw_centres.emplace_back(d->c[0], d->c[1]);
    raw_ids.push_back(d->id);
  }
  const Vec2 raw_offset = mean_centre_offset(raw_centres, raw_ids, lab);
  EXPECT_NEAR(raw_offset.x(), 0.5, 0.05);
  EXPECT_NEAR(raw_offset.y(), 0.5, 0.05);

  DetectorParams params;
  params.decimation = 1.0;
  TagDetector detector(params);
  std::vector<Vec2> centres;
  std::vector<int> ids;
  for (const TagDetection& d : detector.detect(frame)) {
    centres.push_back(d.center);
    ids.push_back(d.id);
    const Vec2 corner_mean = 0.25 * (d.corners[0] + d.corners[1] + d.corners[2] + d.corners[3]);
    EXPECT_NEAR((corner_mean - d.center).norm(), 0.0, 0.1) << "corners shifted like the centre";
  }
  const Vec2 offset = mean_centre_offset(centres, ids, lab);
  EXPECT_NEAR(offset.x(), 0.0, 0.05);
  EXPECT_NEAR(offset.y(), 0.0, 0.05);
}

TEST(TagDetector, NeverModifiesTheCallersImage) {
  const SyntheticLab lab(LabOptions{.cubes = 12, .seed = 5});
  const cv::Mat frame = lab.render();
  cv::Mat bgr;
  cv::cvtColor(frame, bgr, cv::COLOR_GRAY2BGR);
  for (double decimation : {1.0, 2.0}) {
    for (double blur : {0.0, 0.8, -0.5}) {
      DetectorParams params;
      params.decimation = decimation;
      params.blur_sigma = blur;
      TagDetector detector(params);
      for (const cv::Mat& image : {frame, bgr}) {
        const cv::Mat before = image.clone();
        EXPECT_EQ(detector.detect(image).size(), 12u + 6u);
        EXPECT_EQ(cv::norm(image, before, cv::NORM_INF), 0.0)
            << "decimation " << decimation << ", blur " << blur << ", channels " << image.channels();
      }
    }
  }
}

TEST(TagDetector, MaxHammingDecidesWhetherACorruptedTagIsAccepted) {
  SyntheticLab lab(LabOptions{.cubes = 12, .seed = 6});
  sim::CameraScene scene = lab.scene();
  scene.corruptions = {{3, 1u << 7}, {5, (1u << 2) | (1u << 20) | (1u << 30)}};  // 1 and 3 bits
  const cv::Mat frame = lab.render(lab.truth(), scene);
  const auto ids_of = [](const std::vector<TagDetection>& found) {
    std::vector<int> ids;
    for (const TagDetection& d : found) ids.push_back(d.id);
    return ids;
  };
  const auto contains = [](const std::vector<int>& ids, int id) {
    return std::find(ids.begin(), ids.end(), id) != ids.end();
  };
  TagDetector strict{DetectorParams{}};
  const std::vector<int> strict_ids = ids_of(strict.detect(frame));
  EXPECT_FALSE(contains(strict_ids, 3));
  EXPECT_FALSE(contains(strict_ids, 5));
  EXPECT_EQ(strict_ids.size(), 10u + 6u);

  DetectorParams lenient;
  lenient.max_hamming = 2;
  TagDetector tolerant(lenient);
  const std::vector<TagDetection> found = tolerant.detect(frame);
  const auto tag3 = std::find_if(found.begin(), found.end(), [](const TagDetection& d) { return d.id == 3; });
  ASSERT_NE(tag3, found.end()) << "one flipped bit is corrected with max_hamming 2";
  EXPECT_EQ(tag3->hamming, 1);
  EXPECT_FALSE(contains(ids_of(found), 5)) << "three flipped bits are beyond any setting";
}

TEST(TagDetector, ResultsDoNotDependOnTheThreadCount) {
  const SyntheticLab lab(LabOptions{.cubes = 20, .seed = 7});
  const cv::Mat frame = lab.render();
  DetectorParams one;
  DetectorParams two;
  two.threads = 2;
  TagDetector a(one);
  TagDetector b(two);
  const std::vector<TagDetection> x = a.detect(frame);
  const std::vector<TagDetection> y = b.detect(frame);
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    EXPECT_EQ(x[k].id, y[k].id);
    EXPECT_EQ(x[k].center, y[k].center);
    EXPECT_EQ(x[k].decision_margin, y[k].decision_margin);
  }
}

TEST(TagDetector, BadParametersAndFamiliesAreUserErrors) {
  const auto make = [](DetectorParams p) { TagDetector d(p); };
  DetectorParams p;
  p.decimation = 0.5;
  EXPECT_THROW(make(p), UserError);
  p = {};
  p.threads = 0;
  EXPECT_THROW(make(p), UserError);
  p = {};
  p.max_hamming = 3;
  EXPECT_THROW(make(p), UserError);
  p = {};
  p.family = "tag99h1";
  const std::string unknown = testing::user_error_of([&] { make(p); });
  EXPECT_NE(unknown.find("supported: tag36h11, tagStandard41h12"), std::string::npos) << unknown;
  const cv::Mat wrong_type(100, 100, CV_16UC1, cv::Scalar(0));
  TagDetector d{DetectorParams{}};
  EXPECT_THROW(d.detect(wrong_type), UserError);
}

// A 1x1 frame crashed AprilTag (SIGSEGV): images too small for the quad search are refused,
// whatever the decimation, and the smallest one taken is searched without harm.
TEST(TagDetector, RefusesImagesTooSmallForTheQuadSearch) {
  TagDetector halving{DetectorParams{}};  // decimation 2: at least 32 px a side
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(4, 4), cv::Size(31, 500), cv::Size(500, 31)}) {
    const cv::Mat image(size, CV_8UC1, cv::Scalar(128));
    const std::string error = testing::user_error_of([&] { halving.detect(image); });
    EXPECT_NE(error.find("the image is " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                         " px; it must be at least 32 px a side"),
              std::string::npos)
        << error;
  }
  EXPECT_TRUE(halving.detect(cv::Mat(32, 32, CV_8UC3, cv::Scalar(0, 128, 255))).empty());
  DetectorParams coarse;
  coarse.decimation = 8.0;
  TagDetector eighth(coarse);
  EXPECT_EQ(min_image_side(coarse), 128);
  EXPECT_THROW(eighth.detect(cv::Mat(127, 127, CV_8UC1, cv::Scalar(128))), UserError);
  EXPECT_TRUE(eighth.detect(cv::Mat(128, 128, CV_8UC1, cv::Scalar(128))).empty());
}

}  // namespace
}  // namespace mmc::vision
