#include "sim/render/png_encoder.hpp"

#include <stdexcept>
#include <string>

#include <png.h>

namespace mmc::sim {
namespace {

png_uint_32 png_format(int type) {
  switch (type) {
    case CV_8UC1: return PNG_FORMAT_GRAY;
    case CV_8UC3: return PNG_FORMAT_BGR;
    case CV_8UC4: return PNG_FORMAT_BGRA;
    default: throw std::invalid_argument("encode_png: the image must be 8-bit grey, BGR or BGRA");
  }
}

}  // namespace

std::vector<std::uint8_t> encode_png(const cv::Mat& image) {
  if (image.empty()) throw std::invalid_argument("encode_png: the image is empty");
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.cols);
  png.height = static_cast<png_uint_32>(image.rows);
  png.format = png_format(image.type());
  // For 8-bit samples the row stride in components is the row step in bytes.
  const auto stride = static_cast<png_int_32>(image.step[0]);
  png_alloc_size_t size = 0;
  if (!png_image_write_to_memory(&png, nullptr, &size, 0, image.data, stride, nullptr)) {
    throw std::runtime_error(std::string("encode_png: libpng: ") + png.message);
  }
  std::vector<std::uint8_t> bytes(size);
  if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.data, stride, nullptr)) {
    throw std::runtime_error(std::string("encode_png: libpng: ") + png.message);
  }
  bytes.resize(size);
  return bytes;
}

}  // namespace mmc::sim
