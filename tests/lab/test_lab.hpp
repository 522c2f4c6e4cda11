#pragma once
// Small sim labs for the lab tests, written into a test's temporary folder: the example lab's
// camera and calibration (tools/examples/lab/), a workspace and cubes of the test's choosing,
// and the options a test varies (input, coil backend, start, time scale, disturbance).

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/cube.hpp"

namespace mmc::testing {

struct TestLabOptions {
  std::vector<CubeType> cubes{CubeType::kRed, CubeType::kBlue};  // cube i carries tag i
  double width = 0.024;  // m, inside the example camera's view
  double height = 0.02;
  std::string input = "coil_cmd";       // the simulated table's "input"
  std::string coil_backend = "emulator";  // "" for a lab without coils
  double time_scale = 3.0;
  nlohmann::json initial = {{"random_seed", 1}, {"allow_contacts", false}};
  nlohmann::json disturbance;  // null for none
  nlohmann::json hand;         // the table's "hand"; null: the example lab's
  nlohmann::json physics;      // the table's own "physics"; null: the planner's
  nlohmann::json executor = nlohmann::json::object();
  nlohmann::json planner = nlohmann::json::object();  // keys over the example lab's
};

/// Writes lab.json, vision.json, tags.json and (with a backend) coils.json into `dir`; returns
/// the path of lab.json. Its LCM URL is kTestLcmUrl.
std::filesystem::path write_test_lab(const std::filesystem::path& dir, const TestLabOptions& options);

/// The example lab's folder.
std::filesystem::path example_lab_dir();

}  // namespace mmc::testing

/// In a test body: skips when a private network namespace is not permitted here, and fails
/// when it is not permitted to root (CI runs as root and must run these tests).
#define MMC_REQUIRE_PRIVATE_NETWORK(run)                                                    \
  if ((run).skipped) {                                                                      \
    if (geteuid() == 0) FAIL() << "cannot make a private network namespace as root: " << *(run).skipped; \
    GTEST_SKIP() << "private network namespace not permitted here: " << *(run).skipped;     \
  }
