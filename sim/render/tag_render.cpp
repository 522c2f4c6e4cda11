#include "sim/render/tag_render.hpp"

#include <algorithm>
#include <cassert>

#include "core/error.hpp"

namespace mmc::sim {

TagPattern::TagPattern(const apriltag_family_t& family, int id, std::uint64_t flipped_bits)
    : width_(family.total_width), border_width_(family.width_at_border) {
  if (id < 0 || static_cast<std::uint32_t>(id) >= family.ncodes) {
    throw UserError("AprilTag family " + std::string(family.name) + " has no tag " +
                    std::to_string(id) + " (ids 0 to " + std::to_string(family.ncodes - 1) + ")");
  }
  assert(width_ >= border_width_ && family.nbits <= 64);
  const int start = (width_ - border_width_) / 2;  // first cell of the border ring
  const bool border_white = family.reversed_border;
  white_.resize(static_cast<std::size_t>(width_ * width_));
  for (int row = 0; row < width_; ++row) {
    for (int column = 0; column < width_; ++column) {
      const int ring = std::min({row, column, width_ - 1 - row, width_ - 1 - column});
      // The border ring, and outside it the opposite colour (where no data bit overrides it).
      white_[static_cast<std::size_t>(row * width_ + column)] =
          ring == start ? border_white : !border_white;
    }
  }
  const std::uint64_t code = family.codes[id] ^ flipped_bits;
  for (std::uint32_t k = 0; k < family.nbits; ++k) {
    // bit_x and bit_y are stored unsigned but may be negative (data outside the border).
    const int column = static_cast<int>(static_cast<std::int32_t>(family.bit_x[k])) + start;
    const int row = static_cast<int>(static_cast<std::int32_t>(family.bit_y[k])) + start;
    assert(column >= 0 && column < width_ && row >= 0 && row < width_);
    const bool set = (code >> (family.nbits - 1 - k)) & 1u;
    white_[static_cast<std::size_t>(row * width_ + column)] = set;
  }
}

std::string TagPattern::to_ascii() const {
  std::string text;
  for (int row = 0; row < width_; ++row) {
    for (int column = 0; column < width_; ++column) text += is_white(column, row) ? '#' : '.';
    text += '\n';
  }
  return text;
}

}  // namespace mmc::sim
