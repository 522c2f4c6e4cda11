// The vision tools as a user runs them: `mmc calibrate-camera` on a frame of the reference tags,
// `mmc vision` on a directory of frames, and the vision node turning frames published over LCM
// into workspace states, inside a private network namespace.

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <thread>

#include <gtest/gtest.h>
#include <lcm/lcm-cpp.hpp>
#include <mmc/field_cmd_t.hpp>
#include <mmc/tag_detections_t.hpp>
#include <mmc/workspace_state_t.hpp>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "tests/support/private_network.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/synthetic_lab.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/lab/lcm_bridge/subscription.hpp"
#include "tools/lab/lcm_bridge/vision_convert.hpp"
#include "vision/vision_json.hpp"

namespace mmc {
namespace {

using nlohmann::json;
using testing::LabOptions;
using testing::SyntheticLab;

void write(const std::filesystem::path& path, const json& j) { std::ofstream(path) << j.dump(2); }

// A lab's files in `dir`: tags.json, calibration.json and vision.json reading from `source`.
std::filesystem::path write_lab_files(const SyntheticLab& lab, const std::filesystem::path& dir,
                                      const json& source, const std::string& lcm_url) {
  write(dir / "tags.json", vision::to_json(lab.tag_table()));
  write(dir / "calibration.json", vision::calibration_to_json(lab.calibrate(), 1280, 1024, lab.references()));
  const json config = {{"lcm_url", lcm_url},
                       {"source", source},
                       {"tag_table", "tags.json"},
                       {"calibration", "calibration.json"},
                       {"workspace", {{"width", lab.truth().workspace.width}, {"height", lab.truth().workspace.height}}},
                       {"cube_radius", lab.truth().cube_radius},
                       {"tag_height", 2.0 * lab.truth().cube_radius}};
  write(dir / "vision.json", config);
  return dir / "vision.json";
}

TEST(CalibrateCameraCommand, FitsAndWritesTheCalibrationFromAFrame) {
  const testing::TempDir dir;
  const SyntheticLab lab(LabOptions{.cubes = 12, .seed = 71});
  cv::imwrite((dir.path() / "reference.png").string(), lab.render());
  const vision::LensModel lens = testing::lens_of(lab.camera(), false);
  json setup = {{"family", "tag36h11"},
                {"reference_tags", vision::to_json(lab.references())},
                {"lens", vision::to_json(lens)}};
  write(dir.path() / "setup.json", setup);
  const auto out = dir.path() / "calibration.json";
  const testing::ProcessResult run =
      testing::run_process({MMC_BINARY, "calibrate-camera", "--setup", (dir.path() / "setup.json").string(),
                            "--frame", (dir.path() / "reference.png").string(), "--out", out.string(),
                            "--overlay", (dir.path() / "check.png").string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("reference tags: 6 found, 0 missing"), std::string::npos) << run.out;
  const vision::CalibrationRecord record = vision::read_calibration_file(out);
  const json written = read_json_file(out);
  EXPECT_LT(written.at("reprojection_rms_px").get<double>(), 0.15);
  ASSERT_TRUE(record.calibration.camera_center().has_value());
  EXPECT_LT((*record.calibration.camera_center() - lab.camera().center()).norm(), 0.001);
  EXPECT_EQ(cv::imread((dir.path() / "check.png").string()).cols, 1280);

  // References the frame does not show: a user error naming them, nothing written.
  setup["reference_tags"][0]["id"] = 500;
  setup["reference_tags"][1]["id"] = 501;
  setup["reference_tags"][2]["id"] = 502;
  write(dir.path() / "setup.json", setup);
  std::filesystem::remove(out);
  const testing::ProcessResult bad =
      testing::run_process({MMC_BINARY, "calibrate-camera", "--setup", (dir.path() / "setup.json").string(),
                            "--frame", (dir.path() / "reference.png").string(), "--out", out.string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("missing: 500, 501, 502"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find((dir.path() / "reference.png").string() + ": camera calibration: 3 reference tags"),
            std::string::npos)
      << bad.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// A 1x1 frame crashed the AprilTag detector (SIGSEGV); frames too small to show 4 reference
// tags are refused, naming the file and the minimum, exit 2.
TEST(CalibrateCameraCommand, RefusesAFrameTooSmallNamingIt) {
  const testing::TempDir dir;
  const SyntheticLab lab(LabOptions{.cubes = 2, .seed = 74});
  write(dir.path() / "setup.json", {{"family", "tag36h11"}, {"reference_tags", vision::to_json(lab.references())}});
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(63, 480)}) {
    const auto frame = dir.path() / ("tiny" + std::to_string(size.width) + ".png");
    cv::imwrite(frame.string(), cv::Mat(size, CV_8UC1, cv::Scalar(200)));
    const testing::ProcessResult run =
        testing::run_process({MMC_BINARY, "calibrate-camera", "--setup", (dir.path() / "setup.json").string(),
                              "--frame", frame.string(), "--out", (dir.path() / "calibration.json").string()});
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_NE(run.err.find(frame.string() + ": the frame is " + std::to_string(size.width) + "x" +
                           std::to_string(size.height) + " px; a calibration frame must be at least 64 px a side"),
              std::string::npos)
        << run.err;
  }
  // Larger than that but too small for the detector's decimation: refused by the detector.
  write(dir.path() / "coarse.json", {{"family", "tag36h11"},
                                     {"reference_tags", vision::to_json(lab.references())},
                                     {"detector", {{"decimation", 32}}}});
  const auto frame = dir.path() / "small.png";
  cv::imwrite(frame.string(), cv::Mat(100, 100, CV_8UC1, cv::Scalar(200)));
  const testing::ProcessResult coarse =
      testing::run_process({MMC_BINARY, "calibrate-camera", "--setup", (dir.path() / "coarse.json").string(),
                            "--frame", frame.string(), "--out", (dir.path() / "calibration.json").string()});
  EXPECT_EQ(coarse.exit_code, 2) << coarse.err;
  EXPECT_NE(coarse.err.find(frame.string() + ": AprilTag detector: the image is 100x100 px; it must be at least 512 px"),
            std::string::npos)
      << coarse.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "calibration.json"));
}

// A frame over OpenCV's pixel limit made OpenCV throw (exit 70), and a 16000x16000 PNG took
// 2.3 GB: frames over mmc's limit are user errors naming the file, exit 2.
TEST(CalibrateCameraCommand, RefusesFramesOverTheImageLimitWithExitTwo) {
  const testing::TempDir dir;
  const SyntheticLab lab(LabOptions{.cubes = 2, .seed = 75});
  write(dir.path() / "setup.json", {{"family", "tag36h11"}, {"reference_tags", vision::to_json(lab.references())}});
  const auto giant = dir.path() / "giant.pgm";
  std::ofstream(giant, std::ios::binary) << "P5\n40000 40000\n255\n" << std::string(64, '\0');
  const auto wide = dir.path() / "wide.png";
  cv::imwrite(wide.string(), cv::Mat(64, 9000, CV_8UC1, cv::Scalar(200)));
  for (const auto& [frame, error] : std::vector<std::pair<std::filesystem::path, std::string>>{
           {giant, ": OpenCV refuses to read it ("}, {wide, ": the image is 9000x64 px; mmc takes images of 1 to 8192"}}) {
    const testing::ProcessResult run =
        testing::run_process({MMC_BINARY, "calibrate-camera", "--setup", (dir.path() / "setup.json").string(),
                              "--frame", frame.string(), "--out", (dir.path() / "calibration.json").string()});
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_NE(run.err.find(frame.string() + error), std::string::npos) << run.err;
  }
}

TEST(VisionCommand, ProcessesADirectoryOfFramesAndDrawsTheOverlay) {
  const testing::TempDir dir;
  const SyntheticLab lab(LabOptions{.cubes = 12, .seed = 72});
  std::filesystem::create_directories(dir.path() / "frames");
  for (int k = 0; k < 3; ++k) {
    cv::imwrite((dir.path() / "frames" / ("f" + std::to_string(k) + ".png")).string(),
                lab.render(lab.truth(), lab.scene(), 10u + static_cast<unsigned>(k)));
  }
  const auto config = write_lab_files(lab, dir.path(), {{"images", {{"path", "frames"}, {"fps", 50}}}}, "memq://");
  const auto overlay = dir.path() / "overlay.png";
  const testing::ProcessResult run =
      testing::run_process({MMC_BINARY, "vision", "--config", config.string(), "--overlay", overlay.string()});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("3 frames (0 rejected)"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("cubes 36, reference 18, unknown id 0"), std::string::npos) << run.err;
  const cv::Mat picture = cv::imread(overlay.string());
  EXPECT_EQ(picture.cols, 1280);
  EXPECT_EQ(picture.channels(), 3);

  const testing::ProcessResult missing = testing::run_process({MMC_BINARY, "vision", "--config", (dir.path() / "none.json").string()});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("none.json"), std::string::npos);
}

// Exit codes of the namespaced body, so a failure says where it happened.
enum NodeRun { kOk = 0, kNoLcm = 10, kNoState = 11, kWrongState = 12, kNoTags = 13, kBadExit = 14 };

TEST(VisionNode, TurnsPublishedFramesIntoWorkspaceStates) {
  const testing::TempDir dir;
  const SyntheticLab lab(LabOptions{.cubes = 12, .seed = 73});
  const auto config = write_lab_files(lab, dir.path(), {{"lcm", "MMC_CAMERA"}}, testing::kTestLcmUrl);
  const cv::Mat frame = lab.render();
  const std::vector<Structure> truth = find_structures(lab.truth());
  const auto run = testing::run_in_private_network([&] {
    testing::ChildProcess node({MMC_BINARY, "vision", "--config", config.string()});
    lcm::LCM lcm(testing::kTestLcmUrl);
    if (!lcm.good()) return static_cast<int>(kNoLcm);
    lcm_bridge::Inbox<workspace_state_t> states(lcm, "MMC_STATE");
    lcm_bridge::Inbox<tag_detections_t> tags(lcm, "MMC_TAGS");
    // One JPEG frame (about 100 kB, within the default socket buffer) at a time, each after its
    // field command, until three states came back: a sanitized node reads slower than loopback
    // delivers, and a raw 1.3 MB frame overflows its socket buffer every time.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    for (std::int64_t seq = 0; states.size() < 3 && std::chrono::steady_clock::now() < deadline; ++seq) {
      field_cmd_t field{};  // the camera cannot see the elevation: the node takes it from here
      field.utime = seq;
      field.seq = seq;
      field.elevation = field_cmd_t::ELEVATION_SOUTH_UP;
      lcm.publish("MMC_FIELD_CMD", &field);
      lcm.handleTimeout(50);
      const camera_frame_t msg = lcm_bridge::to_lcm_jpeg(frame, {1000000 + seq * 100000, seq}, "sim", 80);
      lcm.publish("MMC_CAMERA", &msg);
      const std::size_t before = states.size();
      const auto answer = std::chrono::steady_clock::now() + std::chrono::seconds(5);
      while (states.size() == before && std::chrono::steady_clock::now() < answer) lcm.handleTimeout(20);
    }
    if (states.empty()) return static_cast<int>(kNoState);
    const workspace_state_t& state = states.messages().back();
    bool right = state.num_cubes == 12 && state.num_structures == static_cast<int>(truth.size()) &&
                 state.elevation == field_cmd_t::ELEVATION_SOUTH_UP;
    for (const cube_state_t& c : state.cubes) {
      const CubeState& t = lab.truth().cubes.at(static_cast<std::size_t>(c.id));
      const double error = (Vec2(c.x, c.y) - t.pose.position).norm() / lab.truth().cube_radius;
      right = right && error < 0.05 && c.misses == 0 && c.age >= 1;
    }
    if (!right) return static_cast<int>(kWrongState);
    if (tags.empty() || tags.messages().back().num_detections != 12 + 6) return static_cast<int>(kNoTags);
    return node.stop(SIGTERM, 10.0) == 0 ? static_cast<int>(kOk) : static_cast<int>(kBadExit);
  });
  if (run.skipped) {
    if (geteuid() == 0) FAIL() << "cannot make a private network namespace as root: " << *run.skipped;
    GTEST_SKIP() << "private network namespace not permitted here: " << *run.skipped;
  }
  EXPECT_EQ(run.exit_code, kOk) << "10 no LCM, 11 no state, 12 wrong state, 13 no tags, 14 bad exit";
}

}  // namespace
}  // namespace mmc
