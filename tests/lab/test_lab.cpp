#include "tests/lab/test_lab.hpp"

#include <fstream>

#include "core/json_reader.hpp"
#include "tests/support/private_network.hpp"

namespace mmc::testing {
namespace {

void write(const std::filesystem::path& path, const nlohmann::json& j) { std::ofstream(path) << j.dump(2); }

}  // namespace

std::filesystem::path example_lab_dir() { return std::filesystem::path(MMC_SOURCE_DIR) / "tools/examples/lab"; }

std::filesystem::path write_test_lab(const std::filesystem::path& dir, const TestLabOptions& o) {
  const std::filesystem::path example = example_lab_dir();
  nlohmann::json tags = {{"family", "tag36h11"}, {"cubes", nlohmann::json::array()}};
  for (std::size_t i = 0; i < o.cubes.size(); ++i) {
    tags["cubes"].push_back({{"tag", i}, {"type", std::string(to_string(o.cubes[i]))}});
  }
  write(dir / "tags.json", tags);

  nlohmann::json vision = read_json_file(example / "vision.json");
  vision.erase("lcm_url");
  vision["calibration"] = (example / "calibration.json").string();
  vision["workspace"] = {{"width", o.width}, {"height", o.height}};
  write(dir / "vision.json", vision);

  nlohmann::json lab = read_json_file(example / "sim_lab.json");
  lab["lcm_url"] = kTestLcmUrl;
  lab["time_scale"] = o.time_scale;
  if (o.coil_backend.empty()) {
    lab.erase("coils");
  } else {
    nlohmann::json coils = read_json_file(example / "coils.json");
    coils["backend"] = {{"kind", o.coil_backend}};
    write(dir / "coils.json", coils);
  }
  nlohmann::json& table = lab["table"];
  table["input"] = o.input;
  table["initial"] = o.initial;
  if (!o.disturbance.is_null()) table["disturbance"] = o.disturbance;
  if (!o.hand.is_null()) table["hand"] = o.hand;
  if (!o.physics.is_null()) table["physics"] = o.physics;
  for (const auto& [key, value] : o.executor.items()) lab["executor"][key] = value;
  for (const auto& [key, value] : o.planner.items()) lab["planner"][key] = value;
  write(dir / "lab.json", lab);
  return dir / "lab.json";
}

}  // namespace mmc::testing
