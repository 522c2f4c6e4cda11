// Reading image files within mmc's size limit (vision/image_file.hpp): the size PNG and JPEG
// headers state, files refused before they are decoded, and images beyond OpenCV's own limit
// refused as user errors naming the file instead of OpenCV exceptions.

#include "vision/image_file.hpp"

#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/image_size.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/user_error.hpp"

namespace mmc::vision {
namespace {

std::vector<std::uint8_t> encoded(const std::string& ext, const cv::Mat& image) {
  std::vector<std::uint8_t> bytes;
  EXPECT_TRUE(cv::imencode(ext, image, bytes));
  return bytes;
}

// The first 33 bytes of a PNG: signature and header chunk, stating width x height, no pixels.
std::string png_header(std::uint32_t width, std::uint32_t height) {
  std::string bytes = "\x89PNG\r\n\x1a\n";
  bytes += std::string("\0\0\0\x0d", 4) + "IHDR";
  for (const std::uint32_t v : {width, height}) {
    for (int shift = 24; shift >= 0; shift -= 8) bytes += static_cast<char>((v >> shift) & 0xff);
  }
  bytes += std::string("\x08\x00\x00\x00\x00", 5) + std::string(4, '\0');  // 8-bit grey; CRC left out
  return bytes;
}

TEST(ImageFile, ReadsTheSizePngAndJpegHeadersState) {
  const cv::Mat image(37, 53, CV_8UC3, cv::Scalar(10, 120, 230));
  EXPECT_EQ(stated_image_size(encoded(".png", image)), cv::Size(53, 37));
  EXPECT_EQ(stated_image_size(encoded(".jpg", image)), cv::Size(53, 37));
  EXPECT_FALSE(stated_image_size(encoded(".bmp", image)).has_value());
  const std::vector<std::uint8_t> jpeg = encoded(".jpg", image);
  EXPECT_FALSE(stated_image_size(std::span(jpeg).first(20)).has_value());  // cut before its frame header
  EXPECT_FALSE(stated_image_size({}).has_value());
}

// A 16000x16000 PNG took 2.3 GB to read; a file stating more than kMaxImageSide a side is refused
// from its header, before anything is decoded, and a decoded one just over the limit too.
TEST(ImageFile, RefusesImagesLargerThanTheLimitNamingTheFile) {
  const testing::TempDir dir;
  const auto huge = dir.path() / "huge.png";
  std::ofstream(huge, std::ios::binary) << png_header(16000, 16000);
  EXPECT_EQ(testing::user_error_of([&] { read_image_file(huge, cv::IMREAD_GRAYSCALE); }),
            huge.string() + ": the image is 16000x16000 px; mmc takes images of 1 to 8192 px a side");
  const auto wide = dir.path() / "wide.bmp";  // BMP: its size is only known once decoded
  cv::imwrite(wide.string(), cv::Mat(1, kMaxImageSide + 1, CV_8UC1, cv::Scalar(0)));
  EXPECT_EQ(testing::user_error_of([&] { read_image_file(wide, cv::IMREAD_UNCHANGED); }),
            wide.string() + ": the image is 8193x1 px; mmc takes images of 1 to 8192 px a side");
  const auto fits = dir.path() / "fits.png";
  cv::imwrite(fits.string(), cv::Mat(1, kMaxImageSide, CV_8UC1, cv::Scalar(7)));
  EXPECT_EQ(read_image_file(fits, cv::IMREAD_GRAYSCALE).cols, kMaxImageSide);
}

// OpenCV throws cv::Exception for images above its 2^30-pixel limit (mmc exited 70 on one);
// such a file is a user error naming it, as is a folder or a file that is no image.
TEST(ImageFile, ImagesOverOpenCvsLimitAndNonImagesAreUserErrors) {
  const testing::TempDir dir;
  const auto giant = dir.path() / "giant.pgm";
  std::ofstream(giant, std::ios::binary) << "P5\n40000 40000\n255\n" << std::string(64, '\0');
  const std::string error = testing::user_error_of([&] { read_image_file(giant, cv::IMREAD_GRAYSCALE); });
  EXPECT_EQ(error.rfind(giant.string() + ": OpenCV refuses to read it (", 0), 0u) << error;
  const auto text = dir.path() / "notes.png";
  std::ofstream(text) << "not an image";
  EXPECT_EQ(testing::user_error_of([&] { read_image_file(text, cv::IMREAD_GRAYSCALE); }),
            text.string() + ": cannot read it as an image");
  EXPECT_EQ(testing::user_error_of([&] { read_image_file(dir.path(), cv::IMREAD_GRAYSCALE); }),
            dir.path().string() + ": cannot read it as an image");
}

}  // namespace
}  // namespace mmc::vision
