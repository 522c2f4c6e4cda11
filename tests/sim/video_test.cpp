// Video files: frames written are the frames read back, with their size and colours.

#include "sim/render/video.hpp"

#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/videoio.hpp>

#include "sim/render/piped_program.hpp"
#include "tests/support/temp_dir.hpp"

namespace mmc::sim {
namespace {

using ::testing::HasSubstr;

struct ReadBack {
  int frames = 0;
  cv::Size size;
  cv::Mat first;
};

ReadBack read_video(const std::filesystem::path& path) {
  cv::VideoCapture capture(path.string(), cv::CAP_FFMPEG);
  ReadBack back;
  if (!capture.isOpened()) return back;
  for (cv::Mat frame; capture.read(frame);) {
    if (back.frames == 0) {
      back.size = frame.size();
      back.first = frame.clone();
    }
    ++back.frames;
  }
  return back;
}

// Lossy codecs change colours a little; flat areas stay within this per channel.
constexpr int kCodecTolerance = 24;

bool near(Rgb a, Rgb b) {
  return std::abs(a.r - b.r) <= kCodecTolerance && std::abs(a.g - b.g) <= kCodecTolerance &&
         std::abs(a.b - b.b) <= kCodecTolerance;
}

// Left half red, right half blue.
cv::Mat two_colour_frame(cv::Size size) {
  cv::Mat frame(size, CV_8UC3, to_bgr({214, 62, 58}));
  frame(cv::Rect(size.width / 2, 0, size.width - size.width / 2, size.height)).setTo(to_bgr({48, 104, 200}));
  return frame;
}

TEST(VideoRecorder, Mp4AndAviFramesReadBackWithTheirCountSizeAndColours) {
  testing::TempDir dir;
  const cv::Size size(320, 240);
  for (const char* name : {"run.mp4", "run.avi"}) {
    const auto path = dir.path() / name;
    {
      VideoRecorder video(path, size, 15.0);
      for (int k = 0; k < 12; ++k) video.write(two_colour_frame(size));
      EXPECT_EQ(video.frames_written(), 12);
    }
    const ReadBack back = read_video(path);
    EXPECT_EQ(back.frames, 12) << name;
    EXPECT_EQ(back.size, size) << name;
    ASSERT_FALSE(back.first.empty()) << name;
    EXPECT_TRUE(near(pixel_rgb(back.first, 80, 120), {214, 62, 58})) << name;
    EXPECT_TRUE(near(pixel_rgb(back.first, 240, 120), {48, 104, 200})) << name;
  }
}

TEST(VideoRecorder, BadFilesAndFramesAreRefused) {
  testing::TempDir dir;
  const cv::Size size(320, 240);
  try {
    VideoRecorder video(dir.path() / "run.mkv", size, 30.0);
    ADD_FAILURE() << "a .mkv file was accepted";
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr("run.mkv"));
    EXPECT_THAT(e.what(), HasSubstr(".mp4"));
  }
  try {
    VideoRecorder video(dir.path() / "nowhere" / "run.mp4", size, 30.0);
    ADD_FAILURE() << "a missing folder was accepted";
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr("nowhere"));
  }
  EXPECT_THROW(VideoRecorder(dir.path() / "run.mp4", size, 0.0), std::invalid_argument);
  try {
    VideoRecorder video(dir.path() / "odd.mp4", cv::Size(321, 240), 30.0);
    ADD_FAILURE() << "an odd width was accepted for MPEG-4";
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr("even"));
  }
  VideoRecorder video(dir.path() / "run.avi", size, 30.0);
  EXPECT_THROW(video.write(cv::Mat(cv::Size(100, 100), CV_8UC3)), std::invalid_argument);
  EXPECT_THROW(video.write(cv::Mat(size, CV_8UC1)), std::invalid_argument);
  EXPECT_EQ(video.frames_written(), 0);
}

// Sets an environment variable for the scope of a test, then restores it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_) {
      setenv(name_, old_->c_str(), 1);
    } else {
      unsetenv(name_);
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(VideoRecorder, WithoutTheFfmpegProgramTheErrorNamesTheFileAndTheProgram) {
  testing::TempDir dir;
  const ScopedEnv path("PATH", dir.path().string());  // an empty folder: no ffmpeg on it
  try {
    VideoRecorder video(dir.path() / "run.mp4", cv::Size(320, 240), 30.0);
    ADD_FAILURE() << "a video was opened without ffmpeg";
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr("run.mp4"));
    EXPECT_THAT(e.what(), HasSubstr("ffmpeg"));
  }
}

TEST(VideoRecorder, AnFfmpegFailureIsAnErrorWithItsMessage) {
  testing::TempDir dir;
  // A file where the folder of the video should be: ffmpeg cannot create the file.
  const auto blocked = dir.path() / "video.mp4";
  std::filesystem::create_directory(blocked);
  VideoRecorder video(blocked, cv::Size(64, 48), 10.0);
  try {
    video.write(two_colour_frame({64, 48}));
    video.finish();
    ADD_FAILURE() << "writing over a folder succeeded";
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr("video.mp4"));
    EXPECT_THAT(e.what(), HasSubstr("ffmpeg"));
  }
}

// The encoder itself (sim/render/piped_program.hpp): bytes in, ffmpeg's file out; a second
// finish does nothing, and writing after it is a programming error.
TEST(PipedProgram, RawFramesBecomeAFileAndFinishingTwiceIsHarmless) {
  testing::TempDir dir;
  const auto path = dir.path() / "grey.avi";
  PipedProgram encoder(kFfmpeg, {"-nostdin", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "gray", "-video_size", "16x8",
                                 "-framerate", "5", "-i", "-", "-c:v", "mjpeg", "-f", "avi", path.string()},
                       path.string());
  const std::vector<std::uint8_t> frame(16 * 8, 128);
  for (int k = 0; k < 3; ++k) encoder.write(frame.data(), frame.size());
  encoder.finish();
  encoder.finish();
  EXPECT_THROW(encoder.write(frame.data(), frame.size()), std::logic_error);
  EXPECT_EQ(read_video(path).frames, 3);
}

// A program that is not there is an error naming what it was for and the package to install.
TEST(PipedProgram, AMissingProgramNamesItsPackage) {
  try {
    PipedProgram missing({"mmc-no-such-program", "mmc-no-such-package", "testing"}, {}, "out.png");
    FAIL() << "started a program that does not exist";
  } catch (const UserError& e) {
    EXPECT_THAT(e.what(), HasSubstr("out.png: testing needs the mmc-no-such-program program"));
    EXPECT_THAT(e.what(), HasSubstr("apt-get install mmc-no-such-package"));
  }
}

Configuration one_red_cube(double x) {
  Configuration c;
  c.workspace = {0.01, 0.005};
  c.cube_radius = 0.0005;
  c.cubes = {{CubeType::kRed, {{x, 0.0025}, 0.0}, std::nullopt}};
  return c;
}

TEST(ConfigurationVideo, KeepsTheSimulatedPaceAtAFixedFrameRate) {
  testing::TempDir dir;
  const auto path = dir.path() / "walk.mp4";
  VideoOptions options;
  options.fps = 10.0;
  options.speedup = 2.0;  // frame k shows simulated time k / 5 s
  options.picture.width = 640;
  const cv::Size size = layout_picture(one_red_cube(0.002).workspace, 640).size;
  {
    ConfigurationVideo video(path, one_red_cube(0.002).workspace, options);
    EXPECT_EQ(video.frame_size(), size);
    // 2 simulated seconds in steps of 1/60 s: frames at 0, 0.2, ..., 2.0 s.
    for (int step = 0; step <= 120; ++step) {
      const double t = step / 60.0;
      video.record(t, one_red_cube(0.002 + 0.003 * t));
    }
    EXPECT_EQ(video.frames_written(), 11);
    // Recording rarely repeats the picture to keep the pace: 2.0 -> 3.0 s is five more frames.
    video.record(3.0, one_red_cube(0.008));
    EXPECT_EQ(video.frames_written(), 16);
    video.hold(0.5);
    EXPECT_EQ(video.frames_written(), 21);
    EXPECT_THROW(video.record(1.0, one_red_cube(0.008)), std::invalid_argument);
  }
  const ReadBack back = read_video(path);
  EXPECT_EQ(back.frames, 21);
  EXPECT_EQ(back.size, size);
  ASSERT_FALSE(back.first.empty());
  // The first frame shows the cube where it started.
  const PictureLayout layout = layout_picture(one_red_cube(0.002).workspace, 640);
  const cv::Point2d inside = layout.world.to_pixel({0.002 + 0.0002, 0.0025 + 0.0002});
  EXPECT_TRUE(near(pixel_rgb(back.first, static_cast<int>(inside.x), static_cast<int>(inside.y)),
                   options.picture.palette.red_cube));
}

}  // namespace
}  // namespace mmc::sim
