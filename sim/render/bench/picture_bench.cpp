// Benchmark of the pictures: wall time to render a configuration, to encode a video frame,
// and of ConfigurationVideo::record between frames (what a simulator pays per step).
//
//   build/sim/mmc_picture_bench [frames]      (default 60 frames per figure)

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "sim/render/picture.hpp"
#include "sim/render/video.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// `n` cubes in a 50 x 50 r_C workspace, in dominoes (connected north-south) on a grid.
mmc::Configuration dominoes(int n) {
  constexpr double r = 0.0005;
  mmc::Configuration c;
  c.workspace = {50 * r, 50 * r};
  c.cube_radius = r;
  c.field.azimuth = 0.3;
  for (int i = 0; i < n; ++i) {
    const int pair = i / 2;
    const double x = (4 + 5 * (pair % 9)) * r;
    const double y = (4 + 5 * (pair / 9) + 2 * (i % 2)) * r;
    c.cubes.push_back({i % 3 == 0 ? mmc::CubeType::kBlue : mmc::CubeType::kRed, {{x, y}, 0.0}, std::nullopt});
  }
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 60;
  if (frames <= 0) {
    std::fprintf(stderr, "usage: mmc_picture_bench [frames > 0]\n");
    return 2;
  }
  std::printf("render_picture, ms per picture (%d pictures each)\n", frames);
  std::printf("%8s %8s %8s %8s\n", "cubes", "640 px", "1000 px", "1920 px");
  for (const int n : {10, 20, 80}) {
    const mmc::Configuration config = dominoes(n);
    std::printf("%8d", n);
    for (const int width : {640, 1000, 1920}) {
      mmc::sim::PictureOptions options;
      options.width = width;
      const auto start = Clock::now();
      for (int k = 0; k < frames; ++k) mmc::sim::render_picture(config, options);
      std::printf(" %8.2f", ms_since(start) / frames);
    }
    std::printf("\n");
  }

  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const mmc::Configuration config = dominoes(20);
  mmc::sim::PictureOptions options;
  const cv::Mat frame = mmc::sim::render_picture(config, options);
  std::printf("\nvideo encoding of a %dx%d picture, ms per frame\n", frame.cols, frame.rows);
  for (const char* name : {"mmc_picture_bench.mp4", "mmc_picture_bench.avi"}) {
    const std::filesystem::path path = dir / name;
    {
      mmc::sim::VideoRecorder video(path, frame.size(), 30.0);
      const auto start = Clock::now();
      for (int k = 0; k < frames; ++k) video.write(frame);
      std::printf("%24s %8.2f\n", name, ms_since(start) / frames);
    }
    std::filesystem::remove(path);
  }

  // Between frames a call only extends the traces: 60 calls per simulated second at 1 fps.
  mmc::sim::VideoOptions slow;
  slow.fps = 1.0;
  const std::filesystem::path path = dir / "mmc_picture_bench_record.avi";
  {
    mmc::sim::ConfigurationVideo video(path, config.workspace, slow);
    mmc::Configuration moving = config;
    const int calls = 600 * frames;
    const auto start = Clock::now();
    for (int k = 1; k <= calls; ++k) {
      for (auto& cube : moving.cubes) cube.pose.position.x() += 1e-7;
      video.record(0.5 + k * 1e-6, moving);  // stays before the second frame
    }
    std::printf("\nConfigurationVideo::record between frames (20 cubes), us per call: %.3f\n",
                1e3 * ms_since(start) / calls);
  }
  std::filesystem::remove(path);
  return 0;
}
