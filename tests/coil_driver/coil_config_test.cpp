// The coil driver configuration: the example file, derived limits, and errors that name the
// file and JSON path.

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "coil_driver/coil_config.hpp"
#include "core/error.hpp"
#include "tests/support/temp_dir.hpp"

namespace mmc::coil {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kExample = std::filesystem::path(MMC_SOURCE_DIR) / "tools/examples/coils/coils.json";

nlohmann::json example_json() {
  std::ifstream in(kExample);
  return nlohmann::json::parse(in);
}

std::string error_of(const mmc::testing::TempDir& dir, const nlohmann::json& doc) {
  const auto path = dir.path() / "coils.json";
  std::ofstream(path) << doc.dump();
  try {
    read_coil_driver_config(path);
  } catch (const UserError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(CoilConfig, TheExampleLoads) {
  const CoilDriverConfig c = read_coil_driver_config(kExample);
  EXPECT_EQ(c.backend.kind, BackendKind::kEmulator);
  // x: 120 turns at 0.12 m → (4/5)^1.5·μ0·1000 T/A.
  EXPECT_NEAR(c.model.actuation()(0, 0), 0.7155417528 * 1.25663706212e-6 * 1000.0, 1e-12);
  EXPECT_EQ(c.model.offset(), Vec3(0.0, 2.0e-5, -4.3e-5));
  // Rate limit from the supply: (24 V − 1.5 Ω·5 A)/8 mH.
  EXPECT_DOUBLE_EQ(c.controller.max_rate.x(), (24.0 - 7.5) / 0.008);
  EXPECT_DOUBLE_EQ(c.controller.max_rate.z(), (24.0 - 1.2 * 4.0) / 0.006);
  EXPECT_EQ(c.controller.limits.max_current, Vec3(5.0, 5.0, 4.0));
  EXPECT_EQ(c.controller.limits.max_power, 80.0);
  EXPECT_EQ(c.controller.max_step, 0.02);
  EXPECT_EQ(c.emulator.channels[2].max_current, 4.0);
  EXPECT_EQ(c.emulator.supply_voltage, 24.0);
}

TEST(CoilConfig, AnExplicitRateOnlyTightens) {
  mmc::testing::TempDir dir;
  nlohmann::json doc = example_json();
  doc["coils"][0]["max_rate"] = 100.0;
  doc["coils"][1]["max_rate"] = 1e9;
  const auto path = dir.path() / "coils.json";
  std::ofstream(path) << doc.dump();
  const CoilDriverConfig c = read_coil_driver_config(path);
  EXPECT_EQ(c.controller.max_rate.x(), 100.0);
  EXPECT_DOUBLE_EQ(c.controller.max_rate.y(), (24.0 - 7.5) / 0.008);
}

TEST(CoilConfig, ErrorsNameTheFileAndPath) {
  mmc::testing::TempDir dir;
  const auto with = [](auto edit) {
    nlohmann::json doc = example_json();
    edit(doc);
    return doc;
  };
  EXPECT_THAT(error_of(dir, with([](auto& d) { d["maxpower"] = 1; })), HasSubstr("unknown key \"maxpower\""));
  EXPECT_THAT(error_of(dir, with([](auto& d) { d.erase("watchdog_timeout"); })),
              HasSubstr("missing required key \"watchdog_timeout\""));
  EXPECT_THAT(error_of(dir, with([](auto& d) { d["supply_voltage"] = 6.0; })),
              HasSubstr("/coils/0/max_current: the 6 V supply cannot drive max_current 5 A"));
  EXPECT_THAT(error_of(dir, with([](auto& d) { d["coils"][2]["thermal"]["trip_temperature"] = 50.0; })),
              HasSubstr("/coils/2/thermal/trip_temperature: must be above derate_temperature"));
  EXPECT_THAT(error_of(dir, with([](auto& d) { d["coils"].erase(1); })), HasSubstr("/coils: expected 3 coils"));
  EXPECT_THAT(error_of(dir, with([](auto& d) { d["backend"] = {{"kind", "usb"}}; })),
              HasSubstr("/backend/kind: unknown backend \"usb\""));
  EXPECT_THAT(error_of(dir, with([](auto& d) { d["backend"] = {{"kind", "serial"}, {"device", "/dev/x"}, {"baud", 12345}}; })),
              HasSubstr("/backend/baud: unsupported baud rate 12345"));
  EXPECT_THAT(error_of(dir, with([](auto& d) { d["backend"] = {{"kind", "serial"}}; })),
              HasSubstr("/backend: missing required key \"device\""));
  EXPECT_THAT(error_of(dir, with([](auto& d) { d["pivot_elevation"] = 2.0; })), HasSubstr("/pivot_elevation: must be below pi/2"));
  EXPECT_THAT(error_of(dir, with([](auto& d) { d["watchdog_timeout"] = 0.005; })), HasSubstr("must be longer than tick_period"));
  EXPECT_THAT(error_of(dir, with([](auto& d) { d["field_model"]["helmholtz"][2] = {{"turns", 1}, {"radius", 10}}; })),
              HasSubstr("/field_model/helmholtz: the actuation matrix is ill-conditioned: condition number"));
  EXPECT_THAT(error_of(dir, with([](auto& d) { d["field_model"] = {{"calibration", "nowhere.json"}}; })),
              HasSubstr("nowhere.json"));
}

TEST(CoilConfig, SafetySettingsOutsideTheirPhysicalRangeAreErrors) {
  mmc::testing::TempDir dir;
  const auto with = [](const char* key, double value) {
    nlohmann::json doc = example_json();
    doc[key] = value;
    return doc;
  };
  EXPECT_THAT(error_of(dir, with("watchdog_timeout", 1e308)),
              HasSubstr("/watchdog_timeout: expected a number from 0.002 to 5 s, found 1e+308"));
  EXPECT_THAT(error_of(dir, with("max_power", 1e308)), HasSubstr("/max_power: expected a number from 0.1 to 10000 W"));
  EXPECT_THAT(error_of(dir, with("tick_period", 1e-300)), HasSubstr("/tick_period: expected a number from 0.001 to 0.1 s"));
  EXPECT_THAT(error_of(dir, with("status_period", 1e-300)), HasSubstr("/status_period: expected a number from 0.01"));
  EXPECT_THAT(error_of(dir, with("shutdown_timeout", 1e-300)), HasSubstr("/shutdown_timeout: expected a number from 0.1"));
  nlohmann::json doc = example_json();
  doc["coils"][1]["max_current"] = 1e9;
  EXPECT_THAT(error_of(dir, doc), HasSubstr("/coils/1/max_current: expected a number from 0.001 to 100 A"));
  doc = example_json();
  doc["emulator"]["watchdog_timeout"] = 1e308;
  EXPECT_THAT(error_of(dir, doc), HasSubstr("/emulator/watchdog_timeout: expected a number from 0.002 to 60 s"));
}

TEST(CoilConfig, ACalibrationFileIsFoundNextToTheConfiguration) {
  mmc::testing::TempDir dir;
  std::ofstream(dir.path() / "cal.json")
      << R"({"matrix": [[9e-4, 0, 0], [0, 9e-4, 0], [0, 0, 1.1e-3]], "offset": [0, 0, 1e-5]})";
  nlohmann::json doc = example_json();
  doc["field_model"] = {{"calibration", "cal.json"}};
  const auto path = dir.path() / "coils.json";
  std::ofstream(path) << doc.dump();
  EXPECT_EQ(read_coil_driver_config(path).model.actuation()(2, 2), 1.1e-3);
}

}  // namespace
}  // namespace mmc::coil
