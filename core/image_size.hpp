#pragma once
// The largest image mmc reads, renders or writes: kMaxImageSide pixels a side (67 megapixels,
// 200 MB as BGR). Lab cameras give 1 to 20 megapixels; anything larger is a typo or a hostile
// file, and a 16000x16000 PNG once took 2.3 GB to read. OpenCV's own limit (2^30 pixels) is far
// above this and fails with an exception of its own; mmc refuses such images first, with an
// error that names the file or key.

#include <optional>
#include <string>

namespace mmc {

inline constexpr int kMaxImageSide = 8192;

/// What is wrong with an image of `width` x `height` pixels, if anything.
inline std::optional<std::string> image_size_problem(long long width, long long height) {
  if (width >= 1 && height >= 1 && width <= kMaxImageSide && height <= kMaxImageSide) return std::nullopt;
  return "the image is " + std::to_string(width) + "x" + std::to_string(height) + " px; mmc takes images of 1 to " +
         std::to_string(kMaxImageSide) + " px a side";
}

}  // namespace mmc
