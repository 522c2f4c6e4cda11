// Frame sources: images in name order with their frame times, videos frame by frame, and clear
// errors for what cannot be opened.

#include "vision/frame_source.hpp"

#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "core/error.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/user_error.hpp"
#include "vision/frame_source_spec.hpp"

namespace mmc::vision {
namespace {

cv::Mat numbered_image(int k) { return cv::Mat(48, 64, CV_8UC1, cv::Scalar(20 * k + 10)); }

// The backend names a configuration may use (vision/frame_source_spec.hpp).
TEST(FrameSourceSpec, CaptureApisAreTheFourNamedOnes) {
  EXPECT_EQ(capture_api("v4l2"), cv::CAP_V4L2);
  EXPECT_EQ(capture_api("gstreamer"), cv::CAP_GSTREAMER);
  EXPECT_EQ(capture_api("ffmpeg"), cv::CAP_FFMPEG);
  EXPECT_EQ(capture_api("any"), cv::CAP_ANY);
  EXPECT_FALSE(capture_api("V4L2").has_value());
  EXPECT_FALSE(capture_api("").has_value());
}

TEST(FrameSource, ImageDirectoryYieldsImagesInNameOrderAtItsFrameRate) {
  const testing::TempDir dir;
  for (int k : {2, 0, 1}) cv::imwrite((dir.path() / ("frame_00" + std::to_string(k) + ".png")).string(), numbered_image(k));
  std::ofstream(dir.path() / "notes.txt") << "not an image";
  const auto source = open_frame_source(ImageDirectorySpec{dir.path(), 4.0});
  for (int k = 0; k < 3; ++k) {
    const std::optional<Frame> frame = source->next();
    ASSERT_TRUE(frame.has_value());
    EXPECT_EQ(frame->seq, k);
    EXPECT_EQ(frame->utime, k * 250000);
    EXPECT_EQ(frame->image.at<std::uint8_t>(0, 0), 20 * k + 10);
  }
  EXPECT_FALSE(source->next().has_value());
}

TEST(FrameSource, VideoFileYieldsEveryFrame) {
  const testing::TempDir dir;
  const std::filesystem::path path = dir.path() / "clip.avi";
  {
    cv::VideoWriter writer(path.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10.0, {64, 48}, false);
    if (!writer.isOpened()) GTEST_SKIP() << "OpenCV cannot write MJPG video here";
    for (int k = 0; k < 5; ++k) writer.write(numbered_image(k));
  }
  const auto source = open_frame_source(VideoFileSpec{path});
  std::int64_t last_utime = -1;
  for (int k = 0; k < 5; ++k) {
    const std::optional<Frame> frame = source->next();
    ASSERT_TRUE(frame.has_value()) << "frame " << k;
    EXPECT_EQ(frame->image.cols, 64);
    EXPECT_GT(frame->utime, last_utime);
    last_utime = frame->utime;
  }
  EXPECT_FALSE(source->next().has_value());
}

TEST(FrameSource, WhatCannotBeOpenedIsAUserErrorNamingIt) {
  const testing::TempDir dir;
  const auto message = [](const FrameSourceSpec& spec) {
    return testing::user_error_of([&] { open_frame_source(spec); });
  };
  EXPECT_NE(message(ImageDirectorySpec{dir.path() / "none", 10.0}).find("none"), std::string::npos);
  EXPECT_NE(message(ImageDirectorySpec{dir.path(), 10.0}).find("no images"), std::string::npos);
  EXPECT_NE(message(VideoFileSpec{dir.path() / "missing.mp4"}).find("missing.mp4"), std::string::npos);
  std::ofstream(dir.path() / "junk.mp4") << "not a video";
  EXPECT_NE(message(VideoFileSpec{dir.path() / "junk.mp4"}).find("junk.mp4"), std::string::npos);
  EXPECT_NE(message(CameraSourceSpec{(dir.path() / "video99").string()}).find("video99"), std::string::npos);
}

}  // namespace
}  // namespace mmc::vision
