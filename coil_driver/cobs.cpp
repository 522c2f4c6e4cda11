#include "coil_driver/cobs.hpp"

namespace mmc::coil {
namespace {

// A code byte says: this many − 1 data bytes follow, then (if the code is below 0xFF and more
// follows) a zero. 0xFF marks a full run of 254 non-zero bytes with no zero after it.
constexpr std::uint8_t kFullRun = 0xFF;

}  // namespace

std::vector<std::uint8_t> cobs_encode(std::span<const std::uint8_t> data) {
  std::vector<std::uint8_t> out;
  out.reserve(data.size() + data.size() / 254 + 2);
  std::size_t code_at = 0;
  std::uint8_t code = 1;
  out.push_back(0);  // placeholder for the first code
  for (const std::uint8_t byte : data) {
    if (byte != 0) {
      out.push_back(byte);
      ++code;
    }
    if (byte == 0 || code == kFullRun) {
      out[code_at] = code;
      code_at = out.size();
      out.push_back(0);
      code = 1;
    }
  }
  out[code_at] = code;
  return out;
}

std::optional<std::vector<std::uint8_t>> cobs_decode(std::span<const std::uint8_t> stuffed) {
  std::vector<std::uint8_t> out;
  out.reserve(stuffed.size());
  std::size_t i = 0;
  while (i < stuffed.size()) {
    const std::uint8_t code = stuffed[i++];
    if (code == 0) return std::nullopt;
    for (std::uint8_t j = 1; j < code; ++j) {
      if (i >= stuffed.size() || stuffed[i] == 0) return std::nullopt;
      out.push_back(stuffed[i++]);
    }
    if (code != kFullRun && i < stuffed.size()) out.push_back(0);
  }
  return out;
}

}  // namespace mmc::coil
