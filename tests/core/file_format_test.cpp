// The "format" member of mmc's JSON files: stated kind and version, checked on reading.

#include "core/file_format.hpp"

#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/json_io.hpp"
#include "core/json_reader.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/user_error.hpp"

namespace mmc {
namespace {

using ::testing::HasSubstr;
using testing::user_error_of;

const nlohmann::json kMotions = {{"motions", {{{"rotate", 0.5}}}}};

TEST(FileFormat, WrittenFilesStateTheirKindAndVersionAndReadBackWithoutIt) {
  testing::TempDir dir;
  const auto path = dir.path() / "m.json";
  write_json_document(path, formats::kMotions, kMotions);
  EXPECT_EQ(read_json_file(path).at("format"), "motions/1");
  EXPECT_EQ(read_json_document(path, {formats::kMotions}), kMotions);
  EXPECT_EQ(read_motions_file(path).size(), 1u);
}

TEST(FileFormat, AFileWithoutAFormatIsReadAsItIs) {
  testing::TempDir dir;
  const auto path = dir.path() / "m.json";
  write_json_file(path, kMotions);
  EXPECT_EQ(read_json_document(path, {formats::kMotions}), kMotions);
}

TEST(FileFormat, AnotherKindANewerVersionAndAMalformedTagAreNamed) {
  testing::TempDir dir;
  const auto path = dir.path() / "m.json";
  write_json_document(path, formats::kConfiguration, kMotions);
  EXPECT_THAT(user_error_of([&] { read_json_document(path, {formats::kMotions, formats::kPlan}); }),
              HasSubstr("m.json: /format: this is a configuration file, expected motions or plan"));
  write_json_document(path, {"motions", 7}, kMotions);
  EXPECT_THAT(user_error_of([&] { read_motions_file(path); }),
              HasSubstr("\"motions/7\" is newer than this mmc reads (motions/1)"));
  for (const char* bad : {"motions", "motions/0", "motions/x", "/1", "motions/1.5"}) {
    nlohmann::json doc = kMotions;
    doc["format"] = bad;
    write_json_file(path, doc);
    EXPECT_THAT(user_error_of([&] { read_motions_file(path); }), HasSubstr("is not KIND/VERSION")) << bad;
  }
}

TEST(FileFormat, EveryKindIsListedOnceWithItsTag) {
  std::vector<std::string> tags;
  for (const FileFormat& f : all_file_formats()) tags.push_back(format_tag(f));
  EXPECT_EQ(tags.size(), 17u);
  EXPECT_EQ(std::set<std::string>(tags.begin(), tags.end()).size(), tags.size());
  EXPECT_EQ(format_tag(formats::kLocalPlan), "local-plan/1");
}

}  // namespace
}  // namespace mmc
