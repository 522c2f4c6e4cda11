// The vision node (tools/lab/vision_node/vision_node.hpp) fails before it runs, naming what is
// wrong: a bus it cannot open, a frame source that is not there. Its runs are in the lab tests
// (mmcd's vision node) and tests/vision/vision_tools_test.cpp (mmc vision).

#include "tools/lab/vision_node/vision_node.hpp"

#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "tests/support/temp_dir.hpp"

namespace mmc {
namespace {

using ::testing::HasSubstr;

std::string error_of(const vision::VisionConfig& config) {
  std::ostringstream log;
  try {
    vision_node::run_vision_node(config, 1, log);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(VisionNode, ABusOrAFrameSourceThatCannotBeOpenedIsNamed) {
  vision::VisionConfig config;
  config.lcm_url = "nosuchprovider://nowhere";
  EXPECT_THAT(error_of(config), HasSubstr("mmc vision: cannot open LCM at \"nosuchprovider://nowhere\""));

  const testing::TempDir dir;
  config.lcm_url = "memq://";
  config.source = vision::FrameSourceSpec{vision::ImageDirectorySpec{dir.path() / "no-frames-here", 10.0}};
  EXPECT_THAT(error_of(config), HasSubstr("no-frames-here"));
}

}  // namespace
}  // namespace mmc
