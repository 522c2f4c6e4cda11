// The coil subcommands of `mmc` as a user runs them: calibrate-coils on the example samples,
// the emulator by hand, and the errors of bad arguments and files.

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "coil_driver/calibration_file.hpp"
#include "coil_driver/firmware_link.hpp"
#include "tests/coil_driver/link_helpers.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"

namespace mmc::coil {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kExamples = std::filesystem::path(MMC_SOURCE_DIR) / "tools/examples/coils";

mmc::testing::ProcessResult mmc(std::vector<std::string> args) {
  args.insert(args.begin(), MMC_BINARY);
  return mmc::testing::run_process(args);
}

TEST(MmcCalibrateCoils, FitsTheExampleSamplesAndWritesACalibration) {
  mmc::testing::TempDir dir;
  const auto out = dir.path() / "calibration.json";
  const auto r = mmc({"calibrate-coils", (kExamples / "samples.csv").string(), "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("condition number of M"));
  EXPECT_THAT(r.out, HasSubstr("residuals over 60 samples"));
  // The samples' header states the true model; 0.5 µT noise over 60 samples recovers it to
  // well under 0.1 µT/A per entry and 0.5 µT in the offset.
  const FieldModel model = read_calibration_file(out);
  Mat3 truth;
  truth << 9.02e-4, 1.1e-5, -6.0e-6, -8.0e-6, 8.95e-4, 4.0e-6, 1.2e-5, -3.0e-6, 1.118e-3;
  EXPECT_LT((model.actuation() - truth).cwiseAbs().maxCoeff(), 1e-7);
  EXPECT_LT((model.offset() - Vec3(1.5e-6, 2.1e-5, -4.3e-5)).cwiseAbs().maxCoeff(), 5e-7);
}

TEST(MmcCalibrateCoils, JsonOutput) {
  const auto r = mmc({"calibrate-coils", (kExamples / "samples.csv").string(), "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["fit"]["samples"], 60);
  EXPECT_EQ(j["matrix"].size(), 3u);
}

TEST(MmcCalibrateCoils, BadSamplesExitTwoNamingTheLine) {
  mmc::testing::TempDir dir;
  const auto csv = dir.path() / "s.csv";
  std::ofstream(csv) << "ix,iy,iz,bx,by,bz\n1,2,3,4e-3,5e-3,6e-3\n1,2,3\n";
  const auto r = mmc({"calibrate-coils", csv.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(csv.string() + ":3: expected 6 values, found 3"));
}

// Samples that read but cannot be fitted, and a folder given as the samples file: the error
// names the file.
TEST(MmcCalibrateCoils, UnfittableSamplesAndAFolderExitTwoNamingTheFile) {
  mmc::testing::TempDir dir;
  const auto csv = dir.path() / "few.csv";
  std::ofstream(csv) << "ix,iy,iz,bx,by,bz\n1,0,0,1e-3,0,0\n0,1,0,0,1e-3,0\n";
  const auto few = mmc({"calibrate-coils", csv.string()});
  EXPECT_EQ(few.exit_code, 2);
  EXPECT_THAT(few.err, HasSubstr(csv.string() + ": calibration: 2 samples cannot determine M and b0"));
  const auto folder = mmc({"calibrate-coils", dir.path().string()});
  EXPECT_EQ(folder.exit_code, 2);
  EXPECT_THAT(folder.err, HasSubstr(dir.path().string() + ": a directory, not a samples file"));
}

TEST(MmcCoilDriver, MissingOrBadConfigurationExitsTwo) {
  EXPECT_EQ(mmc({"coil-driver"}).exit_code, 2);
  mmc::testing::TempDir dir;
  const auto path = dir.path() / "coils.json";
  std::ofstream(path) << R"({"coils": []})";
  const auto r = mmc({"coil-driver", "--config", path.string()});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(path.string() + ": /: missing required key"));
  EXPECT_EQ(mmc({"coil-driver", "--help"}).exit_code, 0);
}

TEST(MmcCoilEmulator, RequiresThePtyFlag) {
  const auto r = mmc({"coil-emulator"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--pty is required"));
}

TEST(MmcCoilEmulator, ServesTheProtocolAndStopsOnSigterm) {
  mmc::testing::TempDir dir;
  const auto device = dir.path() / "coil";
  mmc::testing::ChildProcess emulator({MMC_BINARY, "coil-emulator", "--pty", "--link", device.string()});
  LinkSettings settings;
  settings.device = device.string();
  settings.reconnect_interval = 0.02;
  FirmwareLink link(settings);
  ASSERT_TRUE(testing::pump_until(nullptr, link, [&] { return link.telemetry().has_value(); }));
  EXPECT_EQ(link.version()->firmware, "mmc-coil-emulator");
  EXPECT_EQ(emulator.stop(SIGTERM, 10.0), 0);
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::symlink_status(device)));  // link removed
}

}  // namespace
}  // namespace mmc::coil
