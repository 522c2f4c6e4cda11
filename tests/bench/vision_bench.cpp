// mmc_vision_bench: speed and accuracy of the vision pipeline on synthetic 1280 × 1024 frames
// of 12–20 cubes (tags ~26 px, blur 0.8 px, noise σ 3, 30 % illumination gradient), single
// thread. Prints, per detector setting: ms per frame (tag detection alone and the whole
// pipeline), the detection rate, false detections, and position and heading errors against
// the known poses.
//
//   mmc_vision_bench [--labs N] [--repeats R]

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "tests/support/synthetic_lab.hpp"
#include "vision/cube_poses.hpp"
#include "vision/tag_detector.hpp"
#include "vision/vision_pipeline.hpp"

namespace {

using mmc::vision::DetectorParams;

struct Setting {
  std::string label;
  double decimation;
  int min_white_black_diff;
};

struct Lab {
  mmc::testing::SyntheticLab lab;
  cv::Mat frame;
  mmc::vision::PipelineConfig config;
};

// CPU time of this thread: the figure that does not depend on what else the machine runs.
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  int n_labs = 8;
  int repeats = 3;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--labs") n_labs = std::atoi(argv[i + 1]);
    else if (flag == "--repeats") repeats = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "usage: mmc_vision_bench [--labs N] [--repeats R]\n");
      return 2;
    }
  }
  std::printf("vision benchmark (medians over frames): %d synthetic labs of 12-20 cubes, 1280x1024, tags ~26 px, blur 0.8 px,\n"
              "noise sigma 3, 30%% illumination gradient; single thread; %d timed runs per frame\n\n",
              n_labs, repeats);
  std::vector<Lab> labs;
  int total_cubes = 0;
  for (int k = 0; k < n_labs; ++k) {
    mmc::testing::SyntheticLab lab({.cubes = 12 + (k * 8) / std::max(1, n_labs - 1), .seed = 100u + static_cast<unsigned>(k)});
    cv::Mat frame = lab.render(lab.truth(), lab.scene(), 1000u + static_cast<unsigned>(k));
    const mmc::vision::CalibrationFit fit = lab.calibrate();
    mmc::vision::PipelineConfig config = lab.pipeline_config(fit);
    total_cubes += static_cast<int>(lab.truth().cubes.size());
    labs.push_back({std::move(lab), std::move(frame), std::move(config)});
  }

  const DetectorParams defaults;
  const std::vector<Setting> settings = {
      {"decimation 1, min_white_black_diff 5 (AprilTag's default)", 1.0, 5},
      {"decimation 2, min_white_black_diff 5 (AprilTag's default)", 2.0, 5},
      {"decimation 1, min_white_black_diff 40", 1.0, 40},
      {"decimation 1, min_white_black_diff 20", 1.0, 20},
      {"decimation 2, min_white_black_diff 20", 2.0, 20},
      {"decimation 2, min_white_black_diff 40 (mmc default)", defaults.decimation, defaults.min_white_black_diff},
      {"decimation 3, min_white_black_diff 40", 3.0, 40},
  };
  std::printf("%-58s %9s %9s %9s %8s %6s %10s %10s %10s\n", "setting", "detect", "detect", "pipeline",
              "found", "false", "pos RMS", "head RMS", "head max");
  std::printf("%-58s %9s %9s %9s %8s %6s %10s %10s %10s\n", "", "wall ms", "CPU ms", "CPU ms", "", "", "r_C", "deg", "deg");
  for (const Setting& s : settings) {
    std::vector<double> detect_ms;
    std::vector<double> detect_cpu_ms;
    std::vector<double> pipeline_cpu_ms;
    int found = 0;
    int false_ids = 0;
    double sum_sq = 0.0;
    double heading_sq = 0.0;
    double heading_max = 0.0;
    for (const Lab& l : labs) {
      mmc::vision::PipelineConfig config = l.config;
      config.detector.params.decimation = s.decimation;
      config.detector.params.min_white_black_diff = s.min_white_black_diff;
      config.detector.params.threads = 1;
      mmc::vision::TagDetector detector(config.detector.params);
      for (int r = 0; r < repeats; ++r) {
        const double cpu = thread_cpu_ms();
        const auto start = std::chrono::steady_clock::now();
        const auto found_tags = detector.detect(l.frame);
        detect_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
        detect_cpu_ms.push_back(thread_cpu_ms() - cpu);
      }
      for (int r = 0; r < repeats; ++r) {
        mmc::vision::VisionPipeline pipeline(config);
        const double cpu = thread_cpu_ms();
        const mmc::vision::FrameReport report = pipeline.process(l.frame, 0);
        pipeline_cpu_ms.push_back(thread_cpu_ms() - cpu);
        if (r > 0) continue;
        false_ids += report.observations.tally.unknown_id;
        for (const mmc::vision::CubeObservation& o : report.observations.cubes) {
          const mmc::CubeState& truth = l.lab.truth().cubes[static_cast<std::size_t>(o.cube)];
          sum_sq += (o.pose.position - truth.pose.position).squaredNorm();
          const double e = mmc::degrees(std::abs(mmc::wrap_angle(o.pose.theta - truth.pose.theta)));
          heading_sq += e * e;
          heading_max = std::max(heading_max, e);
          ++found;
        }
      }
    }
    const double r = labs.front().lab.truth().cube_radius;
    std::printf("%-58s %9.2f %9.2f %9.2f %4d/%-3d %6d %10.4f %10.3f %10.3f\n", s.label.c_str(), median(detect_ms),
                median(detect_cpu_ms), median(pipeline_cpu_ms), found, total_cubes, false_ids,
                std::sqrt(sum_sq / std::max(1, found)) / r, std::sqrt(heading_sq / std::max(1, found)), heading_max);
  }
  return 0;
}
