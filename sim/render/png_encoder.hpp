#pragma once
// PNG bytes of an 8-bit picture, through libpng.
//
// Pictures, charts and overlays are written with libpng rather than OpenCV's imgcodecs: that
// module alone brings ~140 shared libraries, and loading them cost every start of `mmc`
// ~0.2 s (docs/architecture.md, "Executables").

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace mmc::sim {

/// The PNG file of an 8-bit grey, BGR or BGRA image. Throws std::invalid_argument for an
/// empty image or another type, std::runtime_error if libpng fails.
std::vector<std::uint8_t> encode_png(const cv::Mat& image);

}  // namespace mmc::sim
