#pragma once
// The black-and-white cell pattern of one AprilTag, built from the code bits of its family as
// the AprilTag library describes it (apriltag_family_t), so any family the library ships can be
// drawn without tag images.
//
// A family's tag is a square of total_width × total_width cells. The detection quad (what
// AprilTag reports the corners of, and what "tag size" means) is the ring of width_at_border
// cells: black on ordinary families, white on "reversed border" families such as
// tagStandard41h12, whose outer ring carries data bits. Cells outside the border ring have the
// opposite colour of the border unless a data bit sits there; data bit k (most significant
// first) is white when set and sits at (bit_x[k], bit_y[k]) counted from the border's
// top-left cell.

#include <cstdint>
#include <string>
#include <vector>

#include <apriltag/apriltag.h>

namespace mmc::sim {

class TagPattern {
 public:
  /// The pattern of tag `id`; `flipped_bits` inverts the given data bits (bit k of the mask is
  /// code bit k, least significant first), to draw a corrupted tag. Throws mmc::UserError
  /// when the family has no tag `id`.
  TagPattern(const apriltag_family_t& family, int id, std::uint64_t flipped_bits = 0);

  /// Cells per side of the whole printed tag.
  int width() const { return width_; }
  /// Cells per side of the detection quad.
  int border_width() const { return border_width_; }
  /// Row 0 is the top of the tag (the side the tag's "up" points to), column 0 its left.
  bool is_white(int column, int row) const {
    return white_[static_cast<std::size_t>(row * width_ + column)];
  }
  /// Rows of '#' (white) and '.' (black), top row first.
  std::string to_ascii() const;

 private:
  int width_;
  int border_width_;
  std::vector<bool> white_;  // row-major
};

}  // namespace mmc::sim
