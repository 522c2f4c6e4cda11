// Named shapes: valid polyominoes of the documented sizes and colourings.

#include "planner/shape_library.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "tests/support/shapes.hpp"

namespace mmc::planner {
namespace {

using ::testing::HasSubstr;
using testing::shape_from_rows;

TEST(ShapeLibrary, RectanglesAreHeightByWidth) {
  for (const Colouring colouring : {Colouring::kCheckerboard, Colouring::kColumns}) {
    for (const auto& [name, height, width] : std::vector<std::tuple<std::string, int, int>>{
             {"3x3", 3, 3}, {"5x2", 5, 2}, {"2x5", 2, 5}, {"10x1", 10, 1}, {"1x10", 1, 10}}) {
      const Target t = named_shape(name, colouring);
      EXPECT_EQ(t.shape.bounding_box().height(), height) << name;
      EXPECT_EQ(t.shape.bounding_box().width(), width) << name;
      EXPECT_EQ(t.shape.size(), static_cast<std::size_t>(height * width));
      EXPECT_TRUE(t.shape.is_valid()) << name << " " << to_string(colouring);
      EXPECT_EQ(t.name, name + " " + std::string(to_string(colouring)));
    }
  }
}

TEST(ShapeLibrary, Colourings) {
  EXPECT_EQ(named_shape("2x3", Colouring::kCheckerboard).shape, shape_from_rows({"BRB", "RBR"}));
  EXPECT_EQ(named_shape("2x3", Colouring::kColumns).shape, shape_from_rows({"RBR", "RBR"}));
  // A one-wide column is one colour; a one-high row alternates either way.
  EXPECT_EQ(named_shape("10x1", Colouring::kColumns).shape.count(CubeType::kRed), 10u);
  EXPECT_EQ(named_shape("1x10", Colouring::kColumns).shape,
            named_shape("1x10", Colouring::kCheckerboard).shape);
}

TEST(ShapeLibrary, LettersAndPlus) {
  for (const std::string name : {"C", "S", "A", "O", "I", "H", "plus"}) {
    const Target t = named_shape(name, Colouring::kCheckerboard);
    EXPECT_TRUE(t.shape.is_valid()) << name;
    EXPECT_TRUE(t.shape.is_connected()) << name;
    EXPECT_GE(t.shape.size(), 11u) << name;
    EXPECT_LE(t.shape.size(), 13u) << name;
  }
  EXPECT_EQ(named_shape("O", Colouring::kCheckerboard).shape,
            shape_from_rows({"BRBR", "R..B", "B..R", "RBRB"}));
  EXPECT_EQ(named_shape("h", Colouring::kCheckerboard).shape,
            named_shape("H", Colouring::kCheckerboard).shape);
  EXPECT_EQ(named_shape("PLUS", Colouring::kCheckerboard).name, "plus checkerboard");
}

TEST(ShapeLibrary, SuiteHasTheRectanglesInBothColouringsAndTheLetters) {
  const auto suite = shapes_suite();
  ASSERT_EQ(suite.size(), 17u);
  EXPECT_EQ(suite.front().name, "3x3 columns");
  EXPECT_EQ(suite.back().name, "plus checkerboard");
  for (const Target& t : suite) EXPECT_TRUE(t.shape.is_valid()) << t.name;
  EXPECT_EQ(named_shape_names().size(), 12u);
}

TEST(ShapeLibrary, UnknownNamesAreUserErrors) {
  for (const std::string name : {"Q", "0x3", "3x", "x3", "101x1", "3x3x3", ""}) {
    try {
      named_shape(name, Colouring::kCheckerboard);
      ADD_FAILURE() << name;
    } catch (const UserError& e) {
      EXPECT_THAT(e.what(), HasSubstr("unknown shape")) << name;
      EXPECT_THAT(e.what(), HasSubstr("plus")) << name;
    }
  }
  EXPECT_EQ(parse_colouring("columns"), Colouring::kColumns);
  EXPECT_FALSE(parse_colouring("rows"));
}

}  // namespace
}  // namespace mmc::planner
