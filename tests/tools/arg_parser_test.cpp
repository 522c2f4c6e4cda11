// The subcommands' argument parser.

#include "tools/app/cli/arg_parser.hpp"

#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace mmc::cli {
namespace {

using ::testing::HasSubstr;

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

// The error parse() gives for `args`, or "" when it parses.
std::string parse_error(ArgParser& p, const std::vector<std::string>& args) {
  std::ostringstream out;
  try {
    p.parse(args, out);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

ArgParser checked_parser() {
  ArgParser p("mmc test", "checks");
  p.add_required_option("--config", "C.json", "the configuration");
  p.add_option("--timeout", "S", "time limit", "600", Range::positive());
  p.add_option("--jobs", "J", "threads", "1", Range::between(1, 64));
  p.add_option("--scale", "X", "time scale", std::nullopt, Range::above_up_to(0, 1000));
  p.add_option("--changes", "N", "changes", std::nullopt, Range::at_least(2));
  return p;
}

TEST(ArgParser, RequiredOptionsAndRangesAreCheckedWhenParsing) {
  ArgParser ok = checked_parser();
  EXPECT_EQ(parse_error(ok, {"--config", "c.json", "--jobs", "64", "--scale", "1000", "--changes", "2"}), "");
  EXPECT_EQ(ok.get_int("--jobs"), 64);
  EXPECT_EQ(ok.get_double("--timeout"), 600.0);

  const auto error_of = [](const std::vector<std::string>& args) {
    ArgParser p = checked_parser();
    return parse_error(p, args);
  };
  EXPECT_THAT(error_of({}), HasSubstr("mmc test: --config C.json is required"));
  EXPECT_THAT(error_of({"--config", "c", "--timeout", "0"}), HasSubstr("--timeout must be positive, got 0"));
  EXPECT_THAT(error_of({"--config", "c", "--timeout", "-3"}), HasSubstr("--timeout must be positive, got -3"));
  EXPECT_THAT(error_of({"--config", "c", "--jobs", "0"}), HasSubstr("--jobs must be within [1, 64], got 0"));
  EXPECT_THAT(error_of({"--config", "c", "--jobs", "65"}), HasSubstr("--jobs must be within [1, 64], got 65"));
  EXPECT_THAT(error_of({"--config", "c", "--scale", "0"}), HasSubstr("--scale must be within (0, 1000], got 0"));
  EXPECT_THAT(error_of({"--config", "c", "--scale", "1000.5"}), HasSubstr("within (0, 1000]"));
  EXPECT_THAT(error_of({"--config", "c", "--changes", "1"}), HasSubstr("--changes must be at least 2, got 1"));
  EXPECT_THAT(error_of({"--config", "c", "--timeout", "soon"}), HasSubstr("--timeout expects a number, got \"soon\""));
  EXPECT_THAT(error_of({"--config", "c", "--timeout", "nan"}), HasSubstr("--timeout expects a number"));
}

TEST(ArgParser, HelpShowsWhatIsRequiredAndTheRanges) {
  ArgParser p = checked_parser();
  std::ostringstream out;
  EXPECT_FALSE(p.parse({"--help"}, out)) << "--help needs no required option";
  EXPECT_THAT(out.str(), HasSubstr("the configuration (required)"));
  EXPECT_THAT(out.str(), HasSubstr("time limit; positive (default: 600)"));
  EXPECT_THAT(out.str(), HasSubstr("threads; within [1, 64] (default: 1)"));
}

TEST(ArgParser, SizesAreWidthByHeight) {
  EXPECT_EQ(parse_size("50x40", "--workspace", 1e4), (std::pair<double, double>{50.0, 40.0}));
  EXPECT_THROW(parse_size("50", "--workspace", 1e4), UsageError);
  EXPECT_THROW(parse_size("0x10", "--workspace", 1e4), UsageError);
  EXPECT_THROW(parse_size("axb", "--workspace", 1e4), UsageError);
  EXPECT_THROW(parse_size("20000x20000", "--workspace", 1e4), UsageError);  // past what a configuration holds
}

}  // namespace
}  // namespace mmc::cli
