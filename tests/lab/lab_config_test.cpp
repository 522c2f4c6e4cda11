// The lab configuration: the example lab, and errors that name the file and the key.

#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/json_io.hpp"
#include "planner/search_effort.hpp"
#include "tests/lab/test_lab.hpp"
#include "tests/support/subprocess.hpp"
#include "tests/support/temp_dir.hpp"
#include "tools/lab/config/lab_config.hpp"

namespace mmc {
namespace {

using nlohmann::json;

void write(const std::filesystem::path& path, const json& j) { std::ofstream(path) << j.dump(2); }

// The message of the UserError that reading `path` throws ("" when it reads).
std::string read_error(const std::filesystem::path& path) {
  try {
    lab::read_lab_config(path);
  } catch (const UserError& e) {
    return e.what();
  }
  return "";
}

TEST(LabConfig, TheExampleLabIsASimLabOfTheLTetrominoCubes) {
  const lab::LabConfig lab = lab::read_lab_config(testing::example_lab_dir() / "sim_lab.json");
  ASSERT_TRUE(lab.sim.has_value());
  ASSERT_TRUE(lab.coils.has_value());
  const Target l = read_target_file(std::filesystem::path(MMC_SOURCE_DIR) / "tools/examples/targets/l_tetromino.json");
  const std::vector<CubeType> cubes = lab.cube_types();
  EXPECT_EQ(cubes.size(), l.shape.size());
  EXPECT_EQ(static_cast<std::size_t>(std::count(cubes.begin(), cubes.end(), CubeType::kRed)),
            l.shape.count(CubeType::kRed));
  EXPECT_EQ(lab.sim->camera.spec.width, lab.vision.pipeline.calibration.image_width);
  EXPECT_EQ(lab.sim->input, lab::SimInput::kCoilCommands);
  EXPECT_EQ(lab.sim_params.max_angular_speed, lab.executor.max_angular_speed);
  EXPECT_LE(lab.executor.field_magnitude, lab.coils->controller.command.max_magnitude);
}

// The named example labs: matched, the literature's friction on the table only, and a
// combination a real lab would plausibly see.
TEST(LabConfig, ExampleTablesThatAreNotTheModel) {
  const auto read = [](const char* name) { return lab::read_lab_config(testing::example_lab_dir() / name); };
  const lab::LabConfig matched = read("sim_lab.json");
  EXPECT_EQ(lab::table_physics(matched).friction.nominal_fraction, matched.sim_params.friction.nominal_fraction);
  EXPECT_TRUE(lab::table_physics(matched).per_cube.empty());

  const lab::LabConfig friction = read("sim_lab_reference_friction.json");
  EXPECT_EQ(lab::table_physics(friction).friction.nominal_fraction, 0.35);
  EXPECT_EQ(friction.sim_params.friction.nominal_fraction, sim::SimParams{}.friction.nominal_fraction);  // the planner's

  const lab::LabConfig like = read("sim_lab_lab_like.json");
  const sim::SimParams table = lab::table_physics(like);
  ASSERT_EQ(table.per_cube.size(), like.cube_types().size());
  bool scattered = false;
  for (const sim::CubeVariation& v : table.per_cube) {
    EXPECT_GE(v.magnet, 0.85);
    EXPECT_LE(v.magnet, 1.15);
    EXPECT_GE(v.friction, 0.8);
    EXPECT_LE(v.friction, 1.2);
    scattered = scattered || v.magnet != 1.0;
  }
  EXPECT_TRUE(scattered);
  EXPECT_EQ(lab::table_physics(like).per_cube, table.per_cube);  // seeded
  EXPECT_EQ(table.max_angular_speed, like.executor.max_angular_speed);
  // The coils' true field: 5 % more per ampere on every axis than the driver's model.
  const coil::FieldModel truth = lab::true_field_model(like);
  const coil::Vec3 current(1.0, -0.5, 0.2);
  const coil::Vec3 nominal = like.coils->model.field(current) - like.coils->model.offset();
  EXPECT_NEAR((truth.field(current) - truth.offset() - 1.05 * nominal).norm(), 0.0, 1e-15);
  EXPECT_NEAR(like.sim->field.azimuth_offset, radians(2.0), 1e-4);
  EXPECT_EQ(like.sim->camera.errors.pose_noise, 5e-5);
  EXPECT_EQ(like.sim->camera.errors.dropped, 0.05);
  EXPECT_EQ(like.sim->camera.errors.latency, 0.1);
}

TEST(LabConfig, RandomStartsHoldTheLabsCubesInTagTableOrderAndFollowTheSeed) {
  const testing::TempDir dir;
  testing::TestLabOptions o;
  o.cubes = {CubeType::kBlue, CubeType::kRed, CubeType::kRed};
  const lab::LabConfig lab = lab::read_lab_config(testing::write_test_lab(dir.path(), o));
  const Configuration a = lab::initial_configuration(lab);
  ASSERT_EQ(a.cubes.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(a.cubes[i].type, o.cubes[i]);
  EXPECT_EQ(a.workspace, lab.workspace());
  EXPECT_EQ(lab::initial_configuration(lab), a);
  EXPECT_NE(lab::initial_configuration(lab, 2), a);
  EXPECT_EQ(lab::initial_configuration(lab, 2), lab::initial_configuration(lab, 2));
}

// The planner's effort past the first plan: none unless asked, the count asked, and a count out
// of range named.
TEST(LabConfig, PlannerImproveSetsTheSearchEffort) {
  const testing::TempDir dir;
  const std::filesystem::path path = testing::write_test_lab(dir.path(), {});
  EXPECT_EQ(lab::read_lab_config(path).planner.effort.improve_local_plans, planner::SearchEffort{}.improve_local_plans);
  json j = read_json_file(path);
  j["planner"] = {{"improve", 100}};
  write(path, j);
  EXPECT_EQ(lab::read_lab_config(path).planner.effort.improve_local_plans, 100);
  j["planner"] = {{"improve", -1}};
  write(path, j);
  EXPECT_NE(read_error(path).find(path.string() + ": /planner/improve: expected an integer from 0 to 1000000"),
            std::string::npos);
}

TEST(LabConfig, ErrorsNameTheFileAndTheKey) {
  const testing::TempDir dir;
  const std::filesystem::path path = testing::write_test_lab(dir.path(), {});
  const std::string file = path.string();
  const json good = read_json_file(path);
  const auto error_with = [&](const std::function<void(json&)>& edit) {
    json j = good;
    edit(j);
    write(path, j);
    return read_error(path);
  };
  EXPECT_EQ(error_with([](json&) {}), "");
  EXPECT_EQ(error_with([](json& j) { j["bogus"] = 1; }).rfind(file + ": /: unknown key \"bogus\"", 0), 0u);
  EXPECT_NE(error_with([](json& j) { j["executor"]["command_rate"] = -5; }).find(file + ": /executor/command_rate"),
            std::string::npos);
  EXPECT_NE(error_with([](json& j) { j["table"]["kind"] = "wood"; }).find(file + ": /table/kind: unknown table"),
            std::string::npos);
  EXPECT_NE(error_with([](json& j) { j["table"]["camera"]["width"] = 640; })
                .find(file + ": /table/camera: 640×768 pixels, but the calibration of"),
            std::string::npos);
  EXPECT_NE(error_with([](json& j) { j["table"]["camera"]["width"] = 16000; })
                .find(file + ": /table/camera: width and height: the image is 16000x768 px; mmc takes images of 1 to 8192"),
            std::string::npos);
  EXPECT_NE(error_with([](json& j) { j.erase("coils"); }).find(file + ": /table: a table moved by coil set-points"),
            std::string::npos);
  EXPECT_NE(error_with([](json& j) { j["table"] = {{"kind", "real"}}; }).find(file + ": /time_scale"),
            std::string::npos);
  EXPECT_NE(error_with([](json& j) { j["vision"] = "missing.json"; }).find("missing.json"), std::string::npos);
  EXPECT_NE(error_with([](json& j) { j["planner"] = {{"jobs", 1000000}}; })
                .find(file + ": /planner/jobs: expected an integer from 1 to 256"),
            std::string::npos);
  EXPECT_NE(error_with([](json& j) { j["planner"] = {{"timeout", 1e-300}}; }).find(file + ": /planner/timeout: expected a number from 0.1"),
            std::string::npos);
  // What the table gets wrong is bounded, and gains need currents to act on.
  EXPECT_NE(error_with([](json& j) { j["table"]["scatter"] = {{"magnet", 0.9}, {"seed", 1}}; })
                .find(file + ": /table/scatter/magnet: expected a number from 0 to 0.5"),
            std::string::npos);
  EXPECT_NE(error_with([](json& j) { j["table"]["field"] = {{"gain", {1.0, 1.0}}}; }).find("/table/field/gain: expected [x, y, z]"),
            std::string::npos);
  EXPECT_NE(error_with([](json& j) {
              j["table"]["input"] = "field_cmd";
              j["table"]["field"] = {{"gain", {1.1, 1.0, 1.0}}};
            }).find("need \"input\": \"coil_cmd\""),
            std::string::npos);
  EXPECT_NE(error_with([](json& j) { j["table"]["camera"]["dropped"] = 1.5; }).find("/table/camera/dropped"),
            std::string::npos);
  EXPECT_NE(error_with([](json& j) { j["table"]["physics"] = {{"friction", {{"rate", -1}}}}; }).find("/table/physics/friction/rate"),
            std::string::npos);
  // A time-scaled table must get the field at least once per simulator step (200 Hz at x8 is
  // 25 Hz of lab time); faster commands make the same scale fine.
  EXPECT_NE(error_with([](json& j) { j["time_scale"] = 8; })
                .find(file + ": /time_scale: at time_scale 8 the executor's command_rate reaches the simulated table "
                             "every 40.0 ms of lab time, coarser than the planner's step of 16.7 ms"),
            std::string::npos);
  EXPECT_NE(error_with([](json& j) {
              j["time_scale"] = 8;
              j["executor"]["command_rate"] = 500;
            }).find("the coil driver's tick_period reaches the simulated table every 40.0 ms"),
            std::string::npos);
  EXPECT_NE(error_with([](json& j) { j["sim_params"] = {{"max_angular_speed", 1.0}}; }).find(file + ": /sim_params"),
            std::string::npos);

  // A start whose cubes are not the tag table's: the start file and the vision file are named.
  write(path, good);
  Configuration start = lab::initial_configuration(lab::read_lab_config(path));
  start.cubes[0].type = CubeType::kBlue;
  write(dir.path() / "start.json", to_json(start));
  const std::string wrong = error_with([](json& j) { j["table"]["initial"] = {{"configuration", "start.json"}}; });
  EXPECT_NE(wrong.find(file + ": /table/initial/configuration: cube 0 of the start is blue"), std::string::npos) << wrong;
  EXPECT_NE(wrong.find("vision.json"), std::string::npos) << wrong;
}

TEST(LabConfig, MmcdAndTheSimNodeReportBadInputWithExitCode2) {
  const testing::TempDir dir;
  const std::filesystem::path path = testing::write_test_lab(dir.path(), {});
  json j = read_json_file(path);
  j["executor"]["stable_states"] = 0;
  write(dir.path() / "bad.json", j);
  const testing::ProcessResult bad = testing::run_process({MMC_MMCD, "--config", (dir.path() / "bad.json").string()});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("bad.json: /executor/stable_states: must be at least 1"), std::string::npos) << bad.err;

  const std::string target = std::string(MMC_SOURCE_DIR) + "/tools/examples/targets/square.json";
  const testing::ProcessResult goal = testing::run_process({MMC_MMCD, "--config", path.string(), "--goal", target});
  EXPECT_EQ(goal.exit_code, 2);
  EXPECT_NE(goal.err.find("the target needs 2 red and 2 blue cubes, the lab has 1 red and 1 blue"), std::string::npos)
      << goal.err;

  j = read_json_file(path);
  j["table"] = {{"kind", "real"}};
  j["time_scale"] = 1;
  write(dir.path() / "real.json", j);
  const testing::ProcessResult real =
      testing::run_process({MMC_BINARY, "sim-node", "--config", (dir.path() / "real.json").string()});
  EXPECT_EQ(real.exit_code, 2);
  EXPECT_NE(real.err.find("the table is real"), std::string::npos) << real.err;
}

}  // namespace
}  // namespace mmc
