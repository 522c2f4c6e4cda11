// The subcommands' argument parser.

#include "tools/cli/arg_parser.hpp"

#include <sstream>

#include <gtest/gtest.h>

namespace mmc::cli {
namespace {

ArgParser parser() {
  ArgParser p("mmc test", "A test command.");
  p.add_positional("FILE", "the input");
  p.add_option("--alpha", "DEG", "an angle", "40");
  p.add_option("--out", "PATH", "where to write");
  p.add_flag("--json", "JSON output");
  return p;
}

TEST(ArgParser, ReadsPositionalsOptionsAndFlags) {
  ArgParser p = parser();
  std::ostringstream out;
  ASSERT_TRUE(p.parse({"in.json", "--alpha=12.5", "--json", "--out", "x.json"}, out));
  EXPECT_EQ(p.positional("FILE"), "in.json");
  EXPECT_DOUBLE_EQ(p.get_double("--alpha"), 12.5);
  EXPECT_TRUE(p.flag("--json"));
  EXPECT_EQ(p.get("--out"), "x.json");
  ArgParser defaults = parser();
  ASSERT_TRUE(defaults.parse({"in.json"}, out));
  EXPECT_DOUBLE_EQ(defaults.get_double("--alpha"), 40.0);
  EXPECT_FALSE(defaults.has("--out"));
  EXPECT_FALSE(defaults.flag("--json"));
}

TEST(ArgParser, HelpIsPrintedNotParsed) {
  ArgParser p = parser();
  std::ostringstream out;
  EXPECT_FALSE(p.parse({"--help"}, out));
  EXPECT_NE(out.str().find("usage: mmc test FILE"), std::string::npos);
  EXPECT_NE(out.str().find("--alpha DEG"), std::string::npos);
  EXPECT_NE(out.str().find("(default: 40)"), std::string::npos);
}

TEST(ArgParser, BadArgumentsAreNamed) {
  const auto error_of = [](const std::vector<std::string>& args) -> std::string {
    ArgParser p = parser();
    std::ostringstream out;
    try {
      p.parse(args, out);
      p.get_double("--alpha");
    } catch (const UsageError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(error_of({"a", "--beta", "1"}).find("unknown option --beta"), std::string::npos);
  EXPECT_NE(error_of({"a", "--out"}).find("--out needs a value PATH"), std::string::npos);
  EXPECT_NE(error_of({"a", "--out", "x", "--out", "y"}).find("--out given twice"), std::string::npos);
  EXPECT_NE(error_of({}).find("missing argument FILE"), std::string::npos);
  EXPECT_NE(error_of({"a", "b"}).find("unexpected argument \"b\""), std::string::npos);
  EXPECT_NE(error_of({"a", "--alpha", "fast"}).find("--alpha expects a number, got \"fast\""), std::string::npos);
  EXPECT_NE(error_of({"a", "--json=1"}).find("--json takes no value"), std::string::npos);
}

TEST(ArgParser, SizesAreWidthByHeight) {
  EXPECT_EQ(parse_size("50x40", "--workspace"), (std::pair<double, double>{50.0, 40.0}));
  EXPECT_THROW(parse_size("50", "--workspace"), UsageError);
  EXPECT_THROW(parse_size("0x10", "--workspace"), UsageError);
  EXPECT_THROW(parse_size("axb", "--workspace"), UsageError);
}

}  // namespace
}  // namespace mmc::cli
