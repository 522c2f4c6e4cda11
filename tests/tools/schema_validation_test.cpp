// The built-in JSON Schema (tools/app/check/schema_text.hpp) and validation against it
// (tools/app/check/schema_validation.hpp), without the mmc binary.

#include "tools/app/check/schema_validation.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tools/app/check/schema_text.hpp"

namespace mmc::check {
namespace {

TEST(SchemaValidation, TheBuiltInTextIsTheRepositorysSchema) {
  const nlohmann::json schema = nlohmann::json::parse(schema_text());
  EXPECT_EQ(schema.at("$schema"), "http://json-schema.org/draft-07/schema#");
  EXPECT_TRUE(has_schema("configuration"));
  EXPECT_TRUE(has_schema("vision"));
  EXPECT_FALSE(has_schema("lab"));
  EXPECT_FALSE(has_schema("teapot"));
}

TEST(SchemaValidation, ErrorsNameTheInnermostPlaceOnly) {
  const nlohmann::json good = {{"format", "target/1"}, {"cubes", {{{"x", 0}, {"y", 0}, {"type", "red"}}}}};
  EXPECT_TRUE(schema_errors(good, "target").empty());
  nlohmann::json bad = good;
  bad["cubes"][0]["type"] = "green";
  bad["colour"] = 1;
  const std::vector<std::string> errors = schema_errors(bad, "target");
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].rfind("/", 0), 0u);
  bool type = false;
  bool unknown = false;
  for (const std::string& e : errors) {
    type = type || e.rfind("/cubes/0/type: ", 0) == 0;
    unknown = unknown || (e.rfind("/: ", 0) == 0 && e.find("colour") != std::string::npos);
  }
  EXPECT_TRUE(type);
  EXPECT_TRUE(unknown);
  bad = good;
  bad["format"] = "target";  // not KIND/VERSION
  EXPECT_FALSE(schema_errors(bad, "target").empty());
  EXPECT_THROW(schema_errors(good, "lab"), std::logic_error);
}

}  // namespace
}  // namespace mmc::check
