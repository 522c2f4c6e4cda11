// The vision files: strict readers that name the file and JSON path, and exact round trips.

#include "vision/vision_json.hpp"

#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "tests/support/synthetic_lab.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/user_error.hpp"
#include "vision/vision_config.hpp"

namespace mmc::vision {
namespace {

using nlohmann::json;

using testing::user_error_of;

TEST(VisionJson, TagTableRoundTripsAndBadTablesAreNamed) {
  const TagTable table{"tag36h11", {{3, CubeType::kRed}, {9, CubeType::kBlue}}};
  const json j = to_json(table);
  EXPECT_EQ(tag_table_from_json(JsonReader(j, "tags.json")), table);

  json bad = j;
  bad["family"] = "tag99h1";
  EXPECT_NE(user_error_of([&] { tag_table_from_json(JsonReader(bad, "tags.json")); }).find("tags.json: /family"),
            std::string::npos);
  bad = j;
  bad["cubes"][1]["tag"] = 3;
  EXPECT_NE(user_error_of([&] { tag_table_from_json(JsonReader(bad, "tags.json")); }).find("/cubes/1/tag: tag 3 is on two cubes"),
            std::string::npos);
  bad = j;
  bad["cubes"][0]["tag"] = 587;
  EXPECT_NE(user_error_of([&] { tag_table_from_json(JsonReader(bad, "tags.json")); }).find("not in tag36h11"),
            std::string::npos);
  bad = j;
  bad["cubes"][0]["colour"] = "red";
  EXPECT_NE(user_error_of([&] { tag_table_from_json(JsonReader(bad, "tags.json")); }).find("unknown key \"colour\""),
            std::string::npos);
}

TEST(VisionJson, CalibrationRoundTripsExactly) {
  const testing::SyntheticLab lab(testing::LabOptions{.cubes = 12, .seed = 61, .distortion = {-0.5, 0.1, 0.0, 0.0, 0.0}});
  const CalibrationFit fit = lab.calibrate();
  const json j = calibration_to_json(fit, 1280, 1024, lab.references());
  const json reparsed = json::parse(j.dump());  // through text, as on disk
  const CalibrationRecord back = calibration_from_json(JsonReader(reparsed, "calibration.json"));
  EXPECT_EQ(back.calibration.image_to_table(), fit.calibration.image_to_table());
  ASSERT_TRUE(back.calibration.lens().has_value());
  EXPECT_EQ(back.calibration.lens()->camera_matrix, fit.calibration.lens()->camera_matrix);
  EXPECT_EQ(back.calibration.lens()->distortion, fit.calibration.lens()->distortion);
  EXPECT_EQ(back.calibration.camera_center(), fit.calibration.camera_center());
  EXPECT_EQ(back.image_width, 1280);
  ASSERT_EQ(back.references.size(), lab.references().size());
  for (std::size_t k = 0; k < back.references.size(); ++k) {
    EXPECT_EQ(back.references[k].id, lab.references()[k].id);
    EXPECT_EQ(back.references[k].pose, lab.references()[k].pose);
    EXPECT_EQ(back.references[k].size, lab.references()[k].size);
  }
  json bad = reparsed;
  bad["camera_center"][2] = -0.3;
  EXPECT_NE(user_error_of([&] { calibration_from_json(JsonReader(bad, "c.json")); }).find("/camera_center"),
            std::string::npos);
  bad = reparsed;
  bad["lens"]["distortion"] = {0.1, 0.2, 0.3};
  EXPECT_NE(user_error_of([&] { calibration_from_json(JsonReader(bad, "c.json")); }).find("/lens/distortion"),
            std::string::npos);
}

TEST(VisionJson, ParameterObjectsApplyTheirKeysAndRejectOthers) {
  const json detector = {{"decimation", 1.5}, {"max_hamming", 1}, {"min_decision_margin", 50}};
  const DetectorSettings s = detector_settings_from_json(JsonReader(detector, "v.json"), "tagStandard41h12");
  EXPECT_EQ(s.params.decimation, 1.5);
  EXPECT_EQ(s.params.max_hamming, 1);
  EXPECT_EQ(s.params.family, "tagStandard41h12");
  EXPECT_EQ(s.min_decision_margin, 50.0);
  EXPECT_EQ(s.params.min_white_black_diff, DetectorParams{}.min_white_black_diff);
  const json slow = {{"decimation", 0.5}};
  EXPECT_NE(user_error_of([&] { detector_settings_from_json(JsonReader(slow, "v.json"), "tag36h11"); }).find("decimation must be from 1 to 32"),
            std::string::npos);
  for (const json& absurd : {json{{"decimation", 1000}}, json{{"threads", 1000000}}}) {
    EXPECT_NE(user_error_of([&] { detector_settings_from_json(JsonReader(absurd, "v.json"), "tag36h11"); })
                  .find("must be from 1 to"),
              std::string::npos)
        << absurd.dump();
  }
  const json tracking = {{"max_misses", 4}, {"max_speed", 0.01}};
  const TrackerParams t = tracker_params_from_json(JsonReader(tracking, "v.json"));
  EXPECT_EQ(t.max_misses, 4);
  EXPECT_EQ(t.max_speed, 0.01);
  const json typo = {{"max_miss", 4}};
  EXPECT_NE(user_error_of([&] { tracker_params_from_json(JsonReader(typo, "v.json")); }).find("unknown key \"max_miss\""),
            std::string::npos);
}

void write(const std::filesystem::path& path, const json& j) { std::ofstream(path) << j.dump(2); }

TEST(VisionConfig, ReadsEveryPartWithPathsRelativeToTheFile) {
  const testing::TempDir dir;
  const testing::SyntheticLab lab(testing::LabOptions{.cubes = 12, .seed = 62});
  std::filesystem::create_directories(dir.path() / "lab");
  write(dir.path() / "lab" / "tags.json", to_json(lab.tag_table()));
  write(dir.path() / "lab" / "calibration.json", calibration_to_json(lab.calibrate(), 1280, 1024, lab.references()));
  json config = {{"source", {{"images", {{"path", "frames"}, {"fps", 5}}}}},
                 {"tag_table", "tags.json"},
                 {"calibration", "calibration.json"},
                 {"workspace", {{"width", 0.068}, {"height", 0.052}}},
                 {"cube_radius", 0.001},
                 {"tag_height", 0.002},
                 {"detector", {{"decimation", 1}}},
                 {"overlay", {{"path", "overlay.png"}}}};
  write(dir.path() / "lab" / "vision.json", config);
  const VisionConfig c = read_vision_config(dir.path() / "lab" / "vision.json");
  EXPECT_EQ(c.pipeline.tags, lab.tag_table());
  EXPECT_EQ(c.pipeline.detector.params.decimation, 1.0);
  EXPECT_EQ(c.pipeline.detector.params.family, "tag36h11");
  const auto& images = std::get<ImageDirectorySpec>(std::get<FrameSourceSpec>(c.source));
  EXPECT_EQ(images.path, dir.path() / "lab" / "frames");
  EXPECT_EQ(images.fps, 5.0);
  ASSERT_TRUE(c.overlay.has_value());
  EXPECT_EQ(c.overlay->path, dir.path() / "lab" / "overlay.png");
  EXPECT_NO_THROW(VisionPipeline{c.pipeline});

  config["source"] = {{"lcm", "MMC_CAMERA"}, {"video", "x.mp4"}};
  write(dir.path() / "lab" / "vision.json", config);
  EXPECT_NE(user_error_of([&] { read_vision_config(dir.path() / "lab" / "vision.json"); }).find("/source: expected exactly one"),
            std::string::npos);
  config["source"] = {{"lcm", "MMC_CAMERA"}};
  config["calibration"] = "missing.json";
  write(dir.path() / "lab" / "vision.json", config);
  EXPECT_NE(user_error_of([&] { read_vision_config(dir.path() / "lab" / "vision.json"); }).find("missing.json"),
            std::string::npos);
}

// A cube carrying a reference tag's id would be taken for a corner of the table: the tag table
// is refused, naming the id, the tag table and the calibration whose reference it is.
TEST(VisionConfig, RefusesATagTableThatPutsAReferenceTagOnACube) {
  const testing::TempDir dir;
  const testing::SyntheticLab lab(testing::LabOptions{.cubes = 3, .seed = 63});
  TagTable tags = lab.tag_table();
  const int reference = lab.references()[2].id;
  tags.cubes[1].tag = reference;
  write(dir.path() / "tags.json", to_json(tags));
  write(dir.path() / "calibration.json", calibration_to_json(lab.calibrate(), 1280, 1024, lab.references()));
  write(dir.path() / "vision.json", {{"source", {{"lcm", "MMC_CAMERA"}}},
                                     {"tag_table", "tags.json"},
                                     {"calibration", "calibration.json"},
                                     {"workspace", {{"width", 0.068}, {"height", 0.052}}},
                                     {"cube_radius", 0.001},
                                     {"tag_height", 0.0}});
  EXPECT_EQ(user_error_of([&] { read_vision_config(dir.path() / "vision.json"); }),
            (dir.path() / "tags.json").string() + ": /cubes/1/tag: tag " + std::to_string(reference) +
                " is a reference tag of " + (dir.path() / "calibration.json").string() + "; a cube cannot carry it");
}

TEST(VisionConfig, CalibrationSetupNeedsFourReferenceTags) {
  const testing::TempDir dir;
  json setup = {{"family", "tag36h11"},
                {"reference_tags", {{{"id", 1}, {"x", 0}, {"y", 0}, {"size", 0.003}},
                                    {{"id", 2}, {"x", 0.05}, {"y", 0}, {"size", 0.003}},
                                    {{"id", 3}, {"x", 0.05}, {"y", 0.04}, {"size", 0.003}}}},
                {"camera_center", {0.03, 0.02, 0.3}}};
  write(dir.path() / "setup.json", setup);
  EXPECT_NE(user_error_of([&] { read_calibration_setup(dir.path() / "setup.json"); }).find("at least 4 reference tags"),
            std::string::npos);
  setup["reference_tags"].push_back({{"id", 4}, {"x", 0}, {"y", 0.04}, {"size", 0.003}, {"theta", 0.5}});
  write(dir.path() / "setup.json", setup);
  const CalibrationSetup s = read_calibration_setup(dir.path() / "setup.json");
  EXPECT_EQ(s.references.size(), 4u);
  EXPECT_EQ(s.references[3].pose.theta, 0.5);
  EXPECT_EQ(*s.camera_center, Eigen::Vector3d(0.03, 0.02, 0.3));
  EXPECT_FALSE(s.lens.has_value());
}

TEST(VisionConfig, ExampleFilesAreValid) {
  const std::filesystem::path examples = std::filesystem::path(MMC_SOURCE_DIR) / "tools/examples/vision";
  for (const char* name : {"vision.json", "vision_lcm.json", "vision_replay.json"}) {
    SCOPED_TRACE(name);
    const VisionConfig config = read_vision_config(examples / name);
    EXPECT_NO_THROW(VisionPipeline{config.pipeline});
  }
  const CalibrationSetup setup = read_calibration_setup(examples / "camera_setup.json");
  EXPECT_EQ(setup.references.size(), 6u);
  EXPECT_TRUE(setup.lens.has_value());
}

}  // namespace
}  // namespace mmc::vision
