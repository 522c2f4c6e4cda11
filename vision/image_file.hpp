#pragma once
// Reading image files within mmc's size limit (core/image_size.hpp): `mmc calibrate-camera
// --frame` and the frames of an image directory; the LCM bridge checks the size a JPEG camera
// frame states the same way before decoding it.
//
// PNG and JPEG state their size in their first bytes, which are read before anything is
// decoded, so a small file claiming a huge image costs no memory; other formats (and a JPEG
// whose size comes after a megabyte of metadata) are checked once decoded. An image beyond
// OpenCV's own limit is refused the same way, never with an OpenCV exception.
//
//   const cv::Mat frame = read_image_file("reference.png", cv::IMREAD_GRAYSCALE);

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>

#include <opencv2/core.hpp>

namespace mmc::vision {

/// The width and height a PNG or JPEG states in `head` (its first bytes), if `head` is one and
/// holds them. Reads only headers, so it is cheap on a whole file's bytes too.
std::optional<cv::Size> stated_image_size(std::span<const std::uint8_t> head);

/// Decodes the image file `path` with imread `flags`. Throws mmc::UserError naming the file when
/// it cannot be read as an image or is larger than kMaxImageSide a side.
cv::Mat read_image_file(const std::filesystem::path& path, int flags);

}  // namespace mmc::vision
