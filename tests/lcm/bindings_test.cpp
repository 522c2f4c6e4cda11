// The generated Python and Java types (lcm_types/CMakeLists.txt): a log written with the C++
// types decodes in Python through tools/python/mmc_lcm_log.py, and the jar lcm-spy loads holds
// a class for every definition.

#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <mmc/field_cmd_t.hpp>
#include <mmc/heartbeat_t.hpp>
#include <mmc/workspace_state_t.hpp>
#include <nlohmann/json.hpp>

#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"

namespace mmc {
namespace {

using ::testing::HasSubstr;

template <typename Message>
void write_event(lcm::LogFile& log, const std::string& channel, std::int64_t utime, const Message& message) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(message.getEncodedSize()));
  message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  lcm::LogEvent event{0, utime, channel, static_cast<int32_t>(bytes.size()), bytes.data()};
  ASSERT_EQ(log.writeEvent(&event), 0);
}

testing::ProcessResult read_in_python(const std::filesystem::path& log) {
  const std::string path = std::string("PYTHONPATH=") + MMC_LCM_PYTHON_DIR + ":" + MMC_SOURCE_DIR + "/tools/python";
  return testing::run_process(
      {"/usr/bin/env", path, MMC_PYTHON, std::string(MMC_SOURCE_DIR) + "/tools/python/mmc_lcm_log.py", log.string()});
}

TEST(PythonBindings, ALogWrittenWithTheCppTypesDecodesInPython) {
  const testing::TempDir dir;
  const auto path = dir.path() / "run.lcm";
  {
    lcm::LogFile log(path.string(), "w");
    ASSERT_TRUE(log.good());
    workspace_state_t state{};
    state.utime = 1'500'000;
    state.seq = 7;
    state.width = 0.025;
    state.cube_radius = 0.0005;
    state.elevation = field_cmd_t::ELEVATION_NORTH_UP;
    state.num_cubes = 2;
    state.cubes.resize(2);
    state.cubes[0].id = 0;
    state.cubes[0].x = 0.0041;
    state.cubes[1].id = 1;
    state.cubes[1].type = cube_state_t::TYPE_BLUE;
    state.cubes[1].theta = -1.25;
    write_event(log, "MMC_STATE", 2'000'000, state);
    heartbeat_t beat{};
    beat.node = "vision";
    beat.status = heartbeat_t::STATUS_WARN;
    beat.message = "a rejected frame";
    write_event(log, "MMC_HEARTBEAT", 2'000'100, beat);
    field_cmd_t field{};
    field.azimuth = 0.5;
    field.magnitude = 0.004;
    write_event(log, "MMC_FIELD_CMD", 2'000'200, field);
    std::uint8_t junk[12] = {1, 2, 3};
    lcm::LogEvent other{0, 2'000'300, "SOMEONE_ELSE", 12, junk};
    ASSERT_EQ(log.writeEvent(&other), 0);
  }
  const testing::ProcessResult r = read_in_python(path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<nlohmann::json> events;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) events.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(events.size(), 4u) << r.out;

  EXPECT_EQ(events[0]["channel"], "MMC_STATE");
  EXPECT_EQ(events[0]["utime"], 2'000'000);
  EXPECT_EQ(events[0]["type"], "workspace_state_t");
  const nlohmann::json& s = events[0]["message"];
  EXPECT_EQ(s["utime"], 1'500'000);
  EXPECT_EQ(s["seq"], 7);
  EXPECT_EQ(s["width"].get<double>(), 0.025);
  EXPECT_EQ(s["elevation"], field_cmd_t::ELEVATION_NORTH_UP);
  ASSERT_EQ(s["cubes"].size(), 2u);
  EXPECT_EQ(s["cubes"][0]["x"].get<double>(), 0.0041);
  EXPECT_EQ(s["cubes"][1]["type"], cube_state_t::TYPE_BLUE);
  EXPECT_EQ(s["cubes"][1]["theta"].get<double>(), -1.25);

  EXPECT_EQ(events[1]["type"], "heartbeat_t");
  EXPECT_EQ(events[1]["message"]["node"], "vision");
  EXPECT_EQ(events[1]["message"]["message"], "a rejected frame");
  EXPECT_EQ(events[1]["message"]["status"], heartbeat_t::STATUS_WARN);

  EXPECT_EQ(events[2]["type"], "field_cmd_t");
  EXPECT_EQ(events[2]["message"]["azimuth"].get<double>(), 0.5);
  EXPECT_EQ(events[2]["message"]["mac"]["bytes"], 32);

  EXPECT_EQ(events[3]["channel"], "SOMEONE_ELSE");
  EXPECT_TRUE(events[3]["type"].is_null());
}

TEST(PythonBindings, AFileThatIsNoLogIsAnErrorNamingIt) {
  const testing::TempDir dir;
  const auto path = dir.path() / "missing.lcm";
  const testing::ProcessResult r = read_in_python(path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("missing.lcm"));
}

TEST(JavaBindings, TheJarHoldsAClassForEveryDefinition) {
  const testing::ProcessResult r = testing::run_process({MMC_JAR_PROGRAM, "tf", MMC_LCM_TYPES_JAR});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::set<std::string> entries;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) entries.insert(line);
  int definitions = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(MMC_SOURCE_DIR) / "lcm_types")) {
    if (entry.path().extension() != ".lcm") continue;
    ++definitions;
    EXPECT_TRUE(entries.contains("mmc/" + entry.path().stem().string() + ".class")) << entry.path().filename();
  }
  EXPECT_GE(definitions, 16);
}

// lcm-spy needs a display, but the part that finds the types does not: its type database, with
// the jar on the class path, finds every mmc type by the fingerprint a message carries.
TEST(JavaBindings, LcmSpysTypeDatabaseFindsEveryType) {
  ASSERT_TRUE(std::filesystem::exists(MMC_SPY_JAR)) << "no lcm.jar of the pip lcm package in .venv/ (tools/bootstrap.sh)";
  std::vector<std::string> command = {MMC_JAVA_PROGRAM, "-Djava.awt.headless=true", "-cp",
                                      std::string(MMC_SPY_JAR) + ":" + MMC_LCM_TYPES_JAR,
                                      std::string(MMC_SOURCE_DIR) + "/tests/lcm/SpyTypes.java"};
  int definitions = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(MMC_SOURCE_DIR) / "lcm_types")) {
    if (entry.path().extension() != ".lcm") continue;
    command.push_back(entry.path().stem().string());
    ++definitions;
  }
  const testing::ProcessResult r = testing::run_process(command);
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  std::size_t found = 0;
  for (std::size_t at = r.out.find("found "); at != std::string::npos; at = r.out.find("found ", at + 1)) ++found;
  EXPECT_EQ(found, static_cast<std::size_t>(definitions)) << r.out;
  EXPECT_EQ(r.out.find("missing "), std::string::npos) << r.out;
}

}  // namespace
}  // namespace mmc
