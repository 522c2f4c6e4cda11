#include "vision/image_file.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <limits>
#include <string_view>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "core/error.hpp"
#include "core/image_size.hpp"

namespace mmc::vision {
namespace {

// Enough of a file to hold its stated size: a PNG's is in its first 24 bytes, a JPEG's after its
// metadata segments (64 kB each at most; cameras write one or two).
constexpr std::size_t kHeadBytes = 1 << 20;

std::uint32_t big_endian(std::span<const std::uint8_t> bytes, std::size_t at, std::size_t count) {
  std::uint32_t v = 0;
  for (std::size_t k = 0; k < count; ++k) v = (v << 8) | bytes[at + k];
  return v;
}

std::optional<cv::Size> png_size(std::span<const std::uint8_t> head) {
  constexpr std::array<std::uint8_t, 8> kSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (head.size() < 24 || !std::equal(kSignature.begin(), kSignature.end(), head.begin())) return std::nullopt;
  const std::string_view chunk = "IHDR";
  if (!std::equal(chunk.begin(), chunk.end(), head.begin() + 12)) return std::nullopt;
  // PNG sizes stop at 2^31 - 1; larger ones still read as too large.
  const auto side = [&](std::size_t at) {
    return static_cast<int>(std::min<std::uint32_t>(big_endian(head, at, 4), std::numeric_limits<int>::max()));
  };
  return cv::Size(side(16), side(20));
}

// The frame header (SOF0..SOF15 but DHT, JPG and DAC) holds precision, height and width.
bool is_start_of_frame(std::uint8_t marker) {
  return marker >= 0xc0 && marker <= 0xcf && marker != 0xc4 && marker != 0xc8 && marker != 0xcc;
}

std::optional<cv::Size> jpeg_size(std::span<const std::uint8_t> head) {
  if (head.size() < 4 || head[0] != 0xff || head[1] != 0xd8) return std::nullopt;
  std::size_t at = 2;
  while (at + 4 <= head.size()) {
    if (head[at] != 0xff) return std::nullopt;  // not a marker where one must be
    const std::uint8_t marker = head[at + 1];
    if (marker == 0xff) {  // fill byte
      ++at;
      continue;
    }
    if (marker == 0x01 || (marker >= 0xd0 && marker <= 0xd8)) {  // markers without a segment
      at += 2;
      continue;
    }
    if (marker == 0xd9 || marker == 0xda) return std::nullopt;  // image data before any frame header
    const std::size_t length = big_endian(head, at + 2, 2);
    if (is_start_of_frame(marker)) {
      if (length < 7 || at + 9 > head.size()) return std::nullopt;
      return cv::Size(static_cast<int>(big_endian(head, at + 7, 2)), static_cast<int>(big_endian(head, at + 5, 2)));
    }
    at += 2 + length;
  }
  return std::nullopt;
}

void check_size(const cv::Size& size, const std::string& what) {
  if (const auto problem = image_size_problem(size.width, size.height)) throw UserError(what + ": " + *problem);
}

}  // namespace

std::optional<cv::Size> stated_image_size(std::span<const std::uint8_t> head) {
  if (auto size = png_size(head)) return size;
  return jpeg_size(head);
}

cv::Mat read_image_file(const std::filesystem::path& path, int flags) {
  std::ifstream in(path, std::ios::binary);
  if (!in || std::filesystem::is_directory(path)) throw UserError(path.string() + ": cannot read it as an image");
  std::vector<std::uint8_t> head(kHeadBytes);
  in.read(reinterpret_cast<char*>(head.data()), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  // Only a size beyond the limit is refused unread: a stated 0 (a JPEG giving its height later)
  // is left to the decoder.
  const auto stated = stated_image_size(head);
  if (stated && (stated->width > kMaxImageSide || stated->height > kMaxImageSide)) check_size(*stated, path.string());
  cv::Mat image;
  try {
    image = cv::imread(path.string(), flags);
  } catch (const cv::Exception& e) {
    throw UserError(path.string() + ": OpenCV refuses to read it (" + e.err + ")");
  }
  if (image.empty()) throw UserError(path.string() + ": cannot read it as an image");
  check_size(image.size(), path.string());
  return image;
}

}  // namespace mmc::vision
