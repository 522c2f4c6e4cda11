// A lab copied with every file it names (tools/lab/config/lab_bundle.hpp): the copy reads as the
// same lab after the originals are gone, and the lab's key stays where it is.

#include <filesystem>

#include <gtest/gtest.h>

#include "core/json_reader.hpp"
#include "tests/lab/test_lab.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/lab/config/lab_bundle.hpp"
#include "tools/lab/config/lab_config.hpp"
#include "tools/lab/lcm_bridge/message_auth.hpp"

namespace mmc::lab {
namespace {

TEST(LabBundle, TheCopyIsTheSameLabAfterTheOriginalsAreGone) {
  const testing::TempDir dir;
  const auto originals = dir.path() / "originals";
  std::filesystem::create_directories(originals);
  testing::TestLabOptions options;
  options.physics = {{"friction", {{"nominal_fraction", 0.35}}}};
  const std::filesystem::path lab_file = testing::write_test_lab(originals, options);
  lcm_bridge::AuthKey::generate().write(dir.path() / "lab.key");
  // The table's physics and the planner's parameters by path, the key beside the folder.
  nlohmann::json doc = read_json_file(lab_file);
  write_json_file(originals / "table.json", doc["table"]["physics"]);
  doc["table"]["physics"] = "table.json";
  write_json_file(originals / "planner.json", {{"magnet", {{"strength", 2.5}}}});
  doc["sim_params"] = "planner.json";
  doc["auth_key"] = "../lab.key";
  write_json_file(lab_file, doc);
  const LabConfig before = read_lab_config(lab_file);

  const auto bundle = dir.path() / "bundle";
  const nlohmann::json sources = copy_lab_bundle(lab_file, bundle);
  std::filesystem::remove_all(originals);

  const LabConfig after = read_lab_config(bundle / "lab.json");
  EXPECT_EQ(after.vision_file, bundle / "vision.json");
  ASSERT_TRUE(after.coils_file);
  EXPECT_EQ(*after.coils_file, bundle / "coils.json");
  EXPECT_TRUE(std::filesystem::exists(bundle / "tags.json"));
  EXPECT_TRUE(std::filesystem::exists(bundle / "camera_calibration.json"));
  ASSERT_TRUE(after.sim && after.sim->physics);
  EXPECT_EQ(after.sim->physics->friction.nominal_fraction, 0.35);
  EXPECT_EQ(after.sim_params.magnet.strength, 2.5);
  EXPECT_EQ(after.sim_params.magnet.strength, before.sim_params.magnet.strength);
  EXPECT_EQ(after.time_scale, before.time_scale);
  EXPECT_EQ(sources.at("lab.json"), std::filesystem::absolute(lab_file).string());
  EXPECT_EQ(sources.at("vision.json"), std::filesystem::absolute(originals / "vision.json").string());
  // The key is a secret: named where it was, not copied.
  ASSERT_TRUE(after.auth_key_file);
  EXPECT_EQ(std::filesystem::weakly_canonical(*after.auth_key_file), std::filesystem::weakly_canonical(dir.path() / "lab.key"));
  EXPECT_FALSE(sources.contains("lab.key"));
  for (const auto& entry : std::filesystem::directory_iterator(bundle)) EXPECT_EQ(entry.path().extension(), ".json") << entry.path();
}

TEST(LabBundle, AMissingFileIsAnErrorNamingIt) {
  const testing::TempDir dir;
  const std::filesystem::path lab_file = testing::write_test_lab(dir.path(), {});
  std::filesystem::remove(dir.path() / "tags.json");
  try {
    copy_lab_bundle(lab_file, dir.path() / "bundle");
    FAIL() << "copied a lab whose tag table is missing";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("tags.json"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mmc::lab
