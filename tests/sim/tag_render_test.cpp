// Tag patterns drawn from a family's code bits match the AprilTag library's own rendering.

#include "sim/render/tag_render.hpp"

#include <memory>

#include <apriltag/common/image_u8.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "vision/tag_family.hpp"

namespace mmc::sim {
namespace {

TEST(TagPattern, MatchesTheLibraryRenderingForBothFamilies) {
  for (const char* name : {"tag36h11", "tagStandard41h12"}) {
    vision::TagFamily family(name);
    for (int id : {0, 1, 17, 200, family.size() - 1}) {
      SCOPED_TRACE(::testing::Message() << name << " id " << id);
      const TagPattern pattern(family.family(), id);
      const std::unique_ptr<image_u8_t, void (*)(image_u8_t*)> oracle(
          apriltag_to_image(family.get(), id), image_u8_destroy);
      ASSERT_EQ(pattern.width(), oracle->width);
      ASSERT_EQ(pattern.width(), oracle->height);
      int differing = 0;
      for (int row = 0; row < oracle->height; ++row) {
        for (int column = 0; column < oracle->width; ++column) {
          const bool white = oracle->buf[row * oracle->stride + column] > 127;
          differing += white != pattern.is_white(column, row);
        }
      }
      EXPECT_EQ(differing, 0) << pattern.to_ascii();
    }
  }
}

TEST(TagPattern, BorderRingIsBlackOnOrdinaryAndWhiteOnReversedFamilies) {
  const vision::TagFamily classic("tag36h11");
  const TagPattern a(classic.family(), 5);
  EXPECT_EQ(a.width(), 10);
  EXPECT_EQ(a.border_width(), 8);
  for (int k = 1; k < 9; ++k) {
    EXPECT_FALSE(a.is_white(k, 1));  // top of the black border
    EXPECT_TRUE(a.is_white(k, 0));   // the white quiet zone outside it
  }
  const vision::TagFamily standard("tagStandard41h12");
  const TagPattern b(standard.family(), 5);
  EXPECT_EQ(b.width(), 9);
  EXPECT_EQ(b.border_width(), 5);
  for (int k = 2; k < 7; ++k) EXPECT_TRUE(b.is_white(k, 2));  // the white border ring
}

TEST(TagPattern, FlippedBitsChangeExactlyThoseCells) {
  const vision::TagFamily family("tag36h11");
  const TagPattern clean(family.family(), 42);
  const TagPattern corrupted(family.family(), 42, 0b1011);
  int differing = 0;
  for (int row = 0; row < clean.width(); ++row) {
    for (int column = 0; column < clean.width(); ++column) {
      differing += clean.is_white(column, row) != corrupted.is_white(column, row);
    }
  }
  EXPECT_EQ(differing, 3);
}

TEST(TagPattern, UnknownIdIsAUserError) {
  const vision::TagFamily family("tag36h11");
  EXPECT_THROW(TagPattern(family.family(), family.size()), UserError);
  EXPECT_THROW(TagPattern(family.family(), -1), UserError);
}

}  // namespace
}  // namespace mmc::sim
