// Cube poses from synthetic frames: every cube found, within the accuracy the issue asks for,
// and every kind of wrong detection rejected and counted.

#include "vision/cube_poses.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "tests/support/synthetic_lab.hpp"

namespace mmc::vision {
namespace {

using testing::LabOptions;
using testing::SyntheticLab;

constexpr double kDeg = radians(1.0);

struct PoseErrors {
  int found = 0;
  double position_rms = 0.0;  // in r_C
  double heading_max = 0.0;   // rad
};

PoseErrors errors(const FrameObservations& seen, const Configuration& truth) {
  PoseErrors e;
  double sum_sq = 0.0;
  for (const CubeObservation& o : seen.cubes) {
    const CubeState& t = truth.cubes[static_cast<std::size_t>(o.cube)];
    sum_sq += (o.pose.position - t.pose.position).squaredNorm();
    e.heading_max = std::max(e.heading_max, std::abs(wrap_angle(o.pose.theta - t.pose.theta)));
    ++e.found;
  }
  e.position_rms = std::sqrt(sum_sq / std::max(1, e.found)) / truth.cube_radius;
  return e;
}

FrameObservations observe(const SyntheticLab& lab, const cv::Mat& frame, const PoseParams& params,
                          const CalibrationFit& fit, const DetectorParams& detector = {}) {
  TagDetector d(detector);
  std::vector<int> reference_ids;
  for (const ReferenceTag& r : lab.references()) reference_ids.push_back(r.id);
  return observe_cubes(d.detect(frame), lab.tag_table(), reference_ids, fit.calibration, params);
}

TEST(CubePoses, EveryCubeFoundWithinAccuracyAtBothDecimations) {
  for (const auto& [cubes, seed] : {std::pair{12, 1u}, std::pair{16, 2u}, std::pair{20, 3u}}) {
    const SyntheticLab lab(LabOptions{.cubes = cubes, .seed = seed});
    const CalibrationFit fit = lab.calibrate();
    const cv::Mat frame = lab.render();
    for (double decimation : {1.0, 2.0}) {
      SCOPED_TRACE(::testing::Message() << cubes << " cubes, decimation " << decimation);
      DetectorParams detector;
      detector.decimation = decimation;
      const PoseParams params{2.0 * lab.truth().cube_radius, 30.0};
      const FrameObservations seen = observe(lab, frame, params, fit, detector);
      EXPECT_EQ(seen.tally.cubes, cubes);
      EXPECT_EQ(seen.tally.reference, 6);
      EXPECT_EQ(seen.tally.unknown_id + seen.tally.low_margin + seen.tally.duplicate, 0);
      const PoseErrors e = errors(seen, lab.truth());
      EXPECT_EQ(e.found, cubes);
      EXPECT_LE(e.position_rms, 0.05) << "position error RMS in r_C";
      EXPECT_LE(e.heading_max, 1.0 * kDeg) << "largest heading error, rad";
    }
  }
}

TEST(CubePoses, IgnoringTheTagHeightMisplacesTheCubes) {
  const SyntheticLab lab(LabOptions{.cubes = 16, .seed = 8});
  const CalibrationFit fit = lab.calibrate();
  const cv::Mat frame = lab.render();
  const double r = lab.truth().cube_radius;
  const PoseErrors right = errors(observe(lab, frame, {2.0 * r, 30.0}, fit), lab.truth());
  const PoseErrors flat = errors(observe(lab, frame, {0.0, 30.0}, fit), lab.truth());
  EXPECT_LE(right.position_rms, 0.05);
  // Cube tops 2 mm up, seen from 0.3 m, appear 0.7 % farther from the nadir: up to ~0.25 r_C.
  EXPECT_GT(flat.position_rms, 0.1);
}

}  // namespace
}  // namespace mmc::vision
