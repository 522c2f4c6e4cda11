// The main() that mmc and mmc-camera share (tools/app/mmc/command_table.hpp): help, version,
// exit codes, and commands that run in mmc-camera (tools/app/mmc/camera_commands.hpp,
// camera_main.cpp, vision_command.cpp) reached through mmc.

#include "tools/app/mmc/command_table.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "tools/app/cli/arg_parser.hpp"
#include "tools/app/mmc/camera_commands.hpp"
#include "tests/support/subprocess.hpp"

namespace mmc::tools {
namespace {

using ::testing::HasSubstr;

int succeeds(const Args& args) { return args.size() == 1 && args[0] == "x" ? 0 : 1; }
int refuses(const Args&) { throw UserError("a bad file"); }
int breaks(const Args&) { throw std::runtime_error("a broken invariant"); }

constexpr Command kTable[] = {
    {"ok", "runs", succeeds},
    {"refuse", "a user error", refuses},
    {"break", "an internal error", breaks},
    {"elsewhere", "runs in a program that is not there", nullptr, "mmc-no-such-program"},
};

int run(std::vector<std::string> words) {
  words.insert(words.begin(), "prog");
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  return run_command_line("prog", "A test program.", kTable, static_cast<int>(argv.size()), argv.data());
}

TEST(CommandTable, ExitCodesSayWhatHappened) {
  EXPECT_EQ(run({"ok", "x"}), cli::kExitOk);
  EXPECT_EQ(run({"ok"}), cli::kExitFailure);
  EXPECT_EQ(run({}), cli::kExitUsage);
  EXPECT_EQ(run({"--help"}), cli::kExitOk);
  EXPECT_EQ(run({"--version"}), cli::kExitOk);
  EXPECT_EQ(run({"nothing"}), cli::kExitUsage);
  EXPECT_EQ(run({"refuse"}), cli::kExitUsage);
  EXPECT_EQ(run({"break"}), cli::kExitInternal);
  EXPECT_EQ(run({"elsewhere"}), cli::kExitInternal) << "a missing program beside this one";
}

TEST(CommandTable, TheCameraCommandsRunHereInMmcCameraAndThroughMmc) {
  constexpr Command here = run_here(kVisionCommand, succeeds);
  EXPECT_EQ(here.run, &succeeds);
  EXPECT_TRUE(here.executable.empty());
  EXPECT_EQ(kVisionCommand.executable, kCameraProgram);

  const testing::ProcessResult list = testing::run_process({MMC_BINARY, "--help"});
  EXPECT_EQ(list.exit_code, 0);
  for (const Command& c : {kVisionCommand, kCalibrateCameraCommand, kSimNodeCommand}) {
    EXPECT_THAT(list.out, HasSubstr(std::string(c.summary)));
    const testing::ProcessResult help = testing::run_process({MMC_BINARY, std::string(c.name), "--help"});
    EXPECT_EQ(help.exit_code, 0) << c.name << ": " << help.err;
    EXPECT_THAT(help.out, HasSubstr("usage: mmc " + std::string(c.name))) << "answered by mmc-camera";
  }
  const testing::ProcessResult bare = testing::run_process({MMC_BINARY, "vision"});
  EXPECT_EQ(bare.exit_code, 2);
  EXPECT_THAT(bare.err, HasSubstr("--config vision.json is required"));
}

}  // namespace
}  // namespace mmc::tools
